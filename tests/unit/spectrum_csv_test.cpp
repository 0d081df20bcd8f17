// The CSV reader: the accepted format, and one test per bad input, each
// asserting that the message names the file and the line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "spectral/input_error.h"
#include "spectral/spectrum_csv.h"

namespace phosphor {
namespace {

class SpectrumCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("phosphor_csv_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::string& text) {
    std::filesystem::path p = dir_ / "spectrum.csv";
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  // Reads `text` expecting failure; checks the message is "FILE:LINE: ..."
  // (or "FILE: ..." for line 0) and contains `fragment`.
  void expectError(const std::string& text, int line, const std::string& fragment,
                   SpectrumCsvOptions options = {}) {
    std::filesystem::path p = write(text);
    try {
      readSpectrumCsv(p, options);
      FAIL() << "no error for:\n" << text;
    } catch (const InputError& e) {
      std::string prefix = p.string() + (line > 0 ? ":" + std::to_string(line) + ": " : ": ");
      std::string what = e.what();
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line: " << what;
      EXPECT_EQ(e.line(), line);
    }
  }

  std::filesystem::path dir_;
};

TEST_F(SpectrumCsv, ReadsMetadataHeaderAndColumns) {
  auto p = write(
      "# name: test lamp\n# source: made for this test\n# a plain comment\n"
      "wavelength_nm,x_bar,y_bar\n\n400,0.1,0.2\n500.5, 0.3 ,0.4\r\n600,1e-3,0\n");
  SpectrumFile f = readSpectrumCsv(p);
  EXPECT_EQ(f.metadata.at("name"), "test lamp");
  EXPECT_EQ(f.metadata.at("source"), "made for this test");
  ASSERT_EQ(f.columns, (std::vector<std::string>{"x_bar", "y_bar"}));
  ASSERT_EQ(f.tables.size(), 2u);
  EXPECT_DOUBLE_EQ(f.column("y_bar").eval(500.5), 0.4);
  EXPECT_DOUBLE_EQ(f.column("x_bar").eval(600), 1e-3);
  EXPECT_EQ(f.tables[0].size(), 3u);
  EXPECT_THROW(f.column("z_bar"), InputError);
}

TEST_F(SpectrumCsv, AcceptsAByteOrderMark) {
  auto p = write("\xEF\xBB\xBFwavelength_nm,value\n400,1\n500,2\n");
  EXPECT_DOUBLE_EQ(readSpectrumCsvSingle(p).eval(450), 1.5);
}

TEST_F(SpectrumCsv, NegativeValuesOnlyWhenTheCallerAllowsThem) {
  std::string text = "wavelength_nm,value\n400,1\n500,-0.5\n";
  expectError(text, 3, "negative value -0.5");
  EXPECT_DOUBLE_EQ(readSpectrumCsvSingle(write(text), {.allowNegative = true}).eval(500), -0.5);
}

TEST_F(SpectrumCsv, MissingFile) {
  std::filesystem::path p = dir_ / "absent.csv";
  try {
    readSpectrumCsv(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ": no such file");
  }
}

TEST_F(SpectrumCsv, EmptyFile) { expectError("", 0, "no header"); }
TEST_F(SpectrumCsv, OnlyComments) { expectError("# name: x\n# nothing else\n", 0, "no header"); }
TEST_F(SpectrumCsv, HeaderWithoutRows) { expectError("wavelength_nm,value\n", 0, "no data rows"); }
TEST_F(SpectrumCsv, SingleRow) { expectError("wavelength_nm,value\n550,1\n", 2, "single row"); }
TEST_F(SpectrumCsv, MissingHeader) { expectError("400,1\n500,2\n", 1, "header line is missing"); }
TEST_F(SpectrumCsv, WrongFirstColumn) { expectError("lambda,value\n400,1\n", 1, "'wavelength_nm'"); }
TEST_F(SpectrumCsv, HeaderWithoutValueColumn) { expectError("wavelength_nm\n400\n", 1, "no value column"); }
TEST_F(SpectrumCsv, DuplicateColumn) { expectError("wavelength_nm,a,a\n400,1,1\n", 1, "twice"); }
TEST_F(SpectrumCsv, EmptyColumnName) { expectError("wavelength_nm,,b\n400,1,1\n", 1, "no name"); }

TEST_F(SpectrumCsv, NonNumericCell) {
  expectError("wavelength_nm,value\n400,1\n500,abc\n", 3, "'abc' is not a number");
}
TEST_F(SpectrumCsv, TrailingGarbageInCell) {
  expectError("wavelength_nm,value\n400,1\n500,2.5x\n", 3, "'2.5x' is not a number");
}
TEST_F(SpectrumCsv, EmptyCell) { expectError("wavelength_nm,value\n400,1\n500,\n", 3, "is empty"); }
TEST_F(SpectrumCsv, TooFewColumns) {
  expectError("wavelength_nm,a,b\n400,1,2\n500,1\n", 3, "expected 3 columns, found 2");
}
TEST_F(SpectrumCsv, TooManyColumns) {
  expectError("wavelength_nm,value\n400,1\n500,1,2\n", 3, "expected 2 columns, found 3");
}
TEST_F(SpectrumCsv, DecimalComma) {
  expectError("wavelength_nm,value\n400,1\n500,0,5\n", 3, "decimal comma");
}
TEST_F(SpectrumCsv, DescendingWavelengths) {
  expectError("wavelength_nm,value\n500,1\n400,1\n", 3, "strictly increasing");
}
TEST_F(SpectrumCsv, DuplicateWavelength) {
  expectError("wavelength_nm,value\n400,1\n500,1\n500,2\n", 4, "not greater than the previous");
}
TEST_F(SpectrumCsv, NegativeWavelength) {
  expectError("wavelength_nm,value\n-5,1\n500,1\n", 2, "not positive");
}
TEST_F(SpectrumCsv, NaNValue) { expectError("wavelength_nm,value\n400,nan\n500,1\n", 2, "not finite"); }
TEST_F(SpectrumCsv, InfValue) { expectError("wavelength_nm,value\n400,1\n500,inf\n", 3, "not finite"); }
TEST_F(SpectrumCsv, OutOfRangeValue) {
  expectError("wavelength_nm,value\n400,1\n500,1e400\n", 3, "out of range");
}
TEST_F(SpectrumCsv, NaNWavelength) {
  expectError("wavelength_nm,value\n400,1\nnan,1\n", 3, "wavelength_nm");
}
TEST_F(SpectrumCsv, SingleColumnReaderRejectsSeveralColumns) {
  auto p = write("wavelength_nm,a,b\n400,1,2\n500,1,2\n");
  EXPECT_THROW(readSpectrumCsvSingle(p), InputError);
}

}  // namespace
}  // namespace phosphor

namespace phosphor {
namespace {

TEST_F(SpectrumCsv, DirectoryInsteadOfFile) {
  try {
    readSpectrumCsv(dir_);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace phosphor
