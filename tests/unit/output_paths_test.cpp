// tools/output_paths.h: outputs checked against inputs and each other by
// real path and inode, staged under hidden names and committed all at
// once; safe file names for batch job folders; the temporary names of
// spectral/atomic_file.h that no output glob matches; batch job folder names.
#include "output_paths.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "batch_manifest.h"
#include "spectral/atomic_file.h"
#include "support/temp_folder.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;
using testing_support::TempFolder;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string checkError(const OutputFiles& files) {
  try {
    files.check();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(TemporaryNames, AreHiddenAndEndInNoOutputExtension) {
  fs::path t = temporaryPathFor("renders/out.exr");
  EXPECT_EQ(t.parent_path(), fs::path("renders"));
  EXPECT_EQ(t.filename().string(), ".out.exr.tmp-" + std::to_string(::getpid()));
  for (const char* ext : {".exr", ".png", ".json", ".csv", ".html"}) EXPECT_NE(t.extension(), ext);
}

TEST(TemporaryNames, WriteTextAtomicallyLeavesOnlyTheFile) {
  TempFolder dir;
  writeTextAtomically(dir.path() / "report.csv", "a,b\n");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(e.path().filename(), "report.csv");
  }
  EXPECT_EQ(files, 1);
}

TEST(OutputFiles, RefusesAnOutputThatIsAnInputByPathLinkOrHardLink) {
  TempFolder dir;
  fs::path scene = dir.write("scene.json", "{}");
  fs::create_symlink(scene, dir.path() / "link.exr");
  fs::create_hard_link(scene, dir.path() / "hard.exr");
  for (const char* name : {"scene.json", "link.exr", "hard.exr", "sub/../scene.json"}) {
    if (std::string(name).rfind("sub", 0) == 0) fs::create_directories(dir.path() / "sub");
    OutputFiles files;
    files.add("-o", dir.path() / name);
    files.protect("the scene", scene);
    EXPECT_NE(checkError(files).find("is the scene"), std::string::npos) << name << ": " << checkError(files);
  }
  EXPECT_EQ(contents(scene), "{}");
}

TEST(OutputFiles, RefusesTwoOutputsThatAreOneFile) {
  TempFolder dir;
  OutputFiles files;
  files.add("-o", dir.path() / "out.png");
  files.add("--falsecolor", dir.path() / "." / "out.png");
  EXPECT_NE(checkError(files).find("are the same file"), std::string::npos) << checkError(files);
}

TEST(OutputFiles, RefusesFoldersDevicesAndMissingFolders) {
  TempFolder dir;
  fs::create_directories(dir.path() / "image.exr");
  OutputFiles folder, device, missing;
  folder.add("-o", dir.path() / "image.exr");
  device.add("-o", "/dev/null");
  missing.add("-o", dir.path() / "no-such-folder" / "x.exr");
  EXPECT_NE(checkError(folder).find("is a folder, not a file"), std::string::npos);
  EXPECT_NE(checkError(device).find("is not a regular file"), std::string::npos);
  EXPECT_NE(checkError(missing).find("does not exist"), std::string::npos);
}

TEST(OutputFiles, ReplacesNothingUntilCommitAndCleansUpWithout) {
  TempFolder dir;
  fs::path a = dir.write("a.exr", "old a"), b = dir.path() / "b.png";
  {
    OutputFiles files;
    files.add("-o", a);
    files.add("--preview", b);
    files.check();
    std::ofstream(files.stagingPath(a)) << "new a";
    // A failure here (the preview not written) must leave a.exr alone.
  }
  EXPECT_EQ(contents(a), "old a");
  EXPECT_FALSE(fs::exists(b));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
  {
    OutputFiles files;
    files.add("-o", a);
    files.add("--preview", b);
    files.check();
    std::ofstream(files.stagingPath(a)) << "new a";
    std::ofstream(files.stagingPath(b)) << "new b";
    files.commit();
  }
  EXPECT_EQ(contents(a), "new a");
  EXPECT_EQ(contents(b), "new b");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

TEST(OutputFiles, ConfinedOutputsMayNotLeaveTheFolderThroughALink) {
  TempFolder dir;
  fs::create_directories(dir.path() / "out");
  fs::create_directories(dir.path() / "elsewhere");
  fs::create_directory_symlink(dir.path() / "elsewhere", dir.path() / "out" / "job");
  OutputFiles inside, outside;
  inside.add("-o", dir.path() / "out" / "image.exr");
  inside.confineTo(dir.path() / "out");
  outside.add("-o", dir.path() / "out" / "job" / "image.exr");
  outside.confineTo(dir.path() / "out");
  EXPECT_EQ(checkError(inside), "");
  EXPECT_NE(checkError(outside).find("lies outside the output folder"), std::string::npos) << checkError(outside);
}

TEST(SafeFileName, KeepsOrdinaryNamesAndDefusesPaths) {
  EXPECT_EQ(safeFileName("000_lamp-LED-B3_flux-2400"), "000_lamp-LED-B3_flux-2400");
  EXPECT_EQ(safeFileName("000_../../../ESCAPED-1"), "000_..-..-..-ESCAPED-1");
  EXPECT_EQ(safeFileName("/etc/passwd"), "etc-passwd");
  EXPECT_EQ(safeFileName(".."), "_");
  EXPECT_EQ(safeFileName("."), "_");
  EXPECT_EQ(safeFileName(""), "_");
  EXPECT_EQ(safeFileName(".hidden"), "hidden");
  EXPECT_EQ(safeFileName("--job"), "job");
  EXPECT_EQ(safeFileName("a\nb\tc\x7f" "d"), "a-b-c-d");
  EXPECT_EQ(safeFileName("Lampe \xc3\xbc \"x\""), "Lampe-x-");
  EXPECT_EQ(safeFileName(std::string(500, 'a')).size(), 200u);
  for (const std::string& s : {std::string("a/b"), std::string(".."), std::string("x\\y"), std::string("C:\\z"),
                               std::string("n\0ul", 4)})
    EXPECT_EQ(safeFileName(s).find_first_of("/\\:\0"), std::string::npos) << s;
}

TEST(LiesUnder, ComparesRealPaths) {
  TempFolder dir;
  fs::create_directories(dir.path() / "out" / "job");
  EXPECT_TRUE(liesUnder(dir.path() / "out" / "job", dir.path() / "out"));
  EXPECT_TRUE(liesUnder(dir.path() / "out" / "new" / "x", dir.path() / "out"));
  EXPECT_FALSE(liesUnder(dir.path() / "out", dir.path() / "out"));
  EXPECT_FALSE(liesUnder(dir.path() / "out" / ".." / "x", dir.path() / "out"));
  EXPECT_FALSE(liesUnder(dir.path() / "outside", dir.path() / "out"));
}

// Job folder names carry the values they were rendered with: a value's sign
// and exponent survive (1e+300 and 1e-300 are two folders, not one name
// that misreads the first), and a path-like value cannot leave the output.
TEST(BatchJobNames, KeepTheValuesTheyNameAndStayOneFolder) {
  TempFolder dir;
  dir.write("base.json", R"({"camera": {"exposure": 1.0}})");
  fs::path manifest = dir.write("sweep.json", R"({
    "scene": "base.json",
    "render": {"spp": 1},
    "vary": [{"name": "exposure", "key": "camera.exposure", "values": [1e+300, 1e-300, "../../up"]}]
  })");
  std::vector<BatchJob> jobs = readBatchManifest(manifest).jobs();
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(safeFileName(jobs[0].name), "000_exposure-1e+300");
  EXPECT_EQ(safeFileName(jobs[1].name), "001_exposure-1e-300");
  EXPECT_EQ(safeFileName(jobs[2].name), "002_exposure-..-..-up");
}

}  // namespace
}  // namespace phosphor
