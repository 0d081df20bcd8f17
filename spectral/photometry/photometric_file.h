#pragma once
// A luminaire's photometric file, read strictly: IES LM-63 (ies_file.cpp)
// or EULUMDAT (eulumdat_file.cpp). Every problem is an InputError naming
// the file, the line and the field. The table is in candela (the file's
// multipliers applied, the ballast factor not: it is reported, a study
// applies it as a light loss factor).

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "photometric_table.h"

namespace phosphor {

struct PhotometricFile {
  std::string path;
  std::string format;  // "IES LM-63-2002", "IES LM-63-1986 (unlabelled)", "EULUMDAT"
  // IES [KEYWORD] lines, or EULUMDAT's named text lines, in file order.
  std::vector<std::pair<std::string, std::string>> keywords;
  // The lamps' rated flux (lm); nullopt for absolute photometry (IES
  // lumens per lamp -1, EULUMDAT a negative number of lamps).
  std::optional<double> ratedLumens;
  int lamps = 1;
  double ballastFactor = 1.0;
  double inputWatts = 0.0;
  // The luminous opening in metres as the file gives it (IES: negative
  // width/length mean a round opening; EULUMDAT: width 0 means round).
  double openingWidthM = 0.0, openingLengthM = 0.0, openingHeightM = 0.0;
  // The angle counts the file states (before symmetry expansion); for
  // EULUMDAT the horizontal count is Mc, the planes of the full circle.
  std::size_t horizontalAnglesInFile = 0, verticalAnglesInFile = 0;
  PhotometricTable table;
};

// Limit on a photometric file's size (real files are a few hundred kB).
// The brightest intensity a file may give, after its multiplier: the
// strongest searchlights reach about 1e9 cd. A larger value is a wrong
// multiplier or unit, and past float range it would turn samples into Inf.
inline constexpr double kMaxCandela = 1e12;
inline constexpr std::uintmax_t kMaxPhotometryBytes = std::uintmax_t(16) << 20;

// By the extension, case-insensitive: .ies or .ldt; anything else throws.
PhotometricFile readPhotometricFile(const std::filesystem::path& path);
// True for the extensions readPhotometricFile reads.
bool isPhotometricFileName(const std::filesystem::path& path);

// The readers on text already in memory; `origin` names it in errors.
PhotometricFile parseIesFile(const std::string& text, const std::string& origin);
PhotometricFile parseEulumdatFile(const std::string& text, const std::string& origin);

}  // namespace phosphor
