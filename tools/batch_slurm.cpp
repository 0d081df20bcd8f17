#include "batch_slurm.h"

#include <fmt/core.h>

#include <cstdio>
#include <stdexcept>

#include "spectral/atomic_file.h"

namespace phosphor {

namespace fs = std::filesystem;

namespace {

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string runCommand(const std::string& command) {
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string output;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  if (::pclose(pipe) != 0) throw std::runtime_error("'" + command + "' failed: " + output);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  return output;
}

}  // namespace

fs::path writeSlurmScript(const BatchManifest& m, std::size_t tasks, const fs::path& out,
                          std::optional<int> threads) {
  fs::path self = fs::read_symlink("/proc/self/exe");
  std::string cpus = threads ? std::to_string(*threads) : "2";
  std::string script = fmt::format(
      "#!/bin/bash\n"
      "# Written by phosphor batch --slurm: one array task per job (and part) of {}.\n"
      "#SBATCH --job-name=phosphor-batch\n"
      "#SBATCH --array=0-{}\n"
      "#SBATCH --cpus-per-task={}\n"
      "#SBATCH --output={}/slurm-%A_%a.out\n"
      "exec {} batch {} --output {} --task \"$SLURM_ARRAY_TASK_ID\" --threads {} -q\n",
      m.file.string(), tasks - 1, cpus, out.string(), shellQuote(self.string()), shellQuote(m.file.string()),
      shellQuote(out.string()), cpus);
  fs::path path = out / "batch.sbatch";
  writeTextAtomically(path, script);
  fs::permissions(path, fs::perms::owner_exec, fs::perm_options::add);
  std::string report = fmt::format(
      "#!/bin/bash\n#SBATCH --job-name=phosphor-report\n#SBATCH --output={}/slurm-report-%j.out\n"
      "exec {} batch {} --output {} --report-only\n",
      out.string(), shellQuote(self.string()), shellQuote(m.file.string()), shellQuote(out.string()));
  writeTextAtomically(out / "report.sbatch", report);
  return path;
}

std::pair<std::string, std::string> submitSlurmScripts(const fs::path& out) {
  std::string id = runCommand("sbatch --parsable " + shellQuote((out / "batch.sbatch").string()));
  std::string report =
      runCommand("sbatch --parsable --dependency=afterok:" + id + " " + shellQuote((out / "report.sbatch").string()));
  return {id, report};
}

}  // namespace phosphor
