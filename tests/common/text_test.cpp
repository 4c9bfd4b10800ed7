// Text in: files under a size limit, numbers parsed whole, UTF-8 checked.
#include "common/text.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace phonoscope::common;

namespace {

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Text, Utf8IsCheckedByTheStandardsRules) {
  EXPECT_TRUE(isUtf8("plain"));
  EXPECT_TRUE(isUtf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"));
  EXPECT_FALSE(isUtf8("\xC3"));              // cut short
  EXPECT_FALSE(isUtf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(isUtf8("\xED\xA0\x80"));      // a surrogate
  EXPECT_FALSE(isUtf8("\xF4\x90\x80\x80"));  // past U+10FFFF
  EXPECT_FALSE(isUtf8("\xFF"));
  EXPECT_EQ(message([] { requireUtf8("a\xFF", "caption"); }), "caption: not UTF-8 text");
}

TEST(Text, NumbersAreParsedWhole) {
  EXPECT_EQ(parseNumber("2.5", "x"), 2.5);
  EXPECT_EQ(message([] { parseNumber("2.5s", "t.tsv:3"); }), "t.tsv:3: bad number '2.5s'");
  EXPECT_EQ(message([] { parseNumber("1e999", "t"); }), "t: bad number '1e999'");
  EXPECT_EQ(message([] { parseNumber("nan", "t"); }), "t: bad number 'nan'");
  EXPECT_EQ(parseFrame("12", "x"), 12);
  EXPECT_EQ(message([] { parseFrame("1.5", "x"); }), "x: frame '1.5' is not a whole number");
}

TEST(Text, WholeNumbersAndSizesAreParsedWholeAndInRange) {
  EXPECT_EQ(parseWhole("-12", "x", -100, 100), -12);
  EXPECT_EQ(message([] { parseWhole("2147483647", "--av-offset", -1000000, 1000000); }),
            "--av-offset: '2147483647' is not a whole number in -1000000..1000000");
  EXPECT_EQ(message([] { parseWhole("99999999999999999999", "x", 0, 9); }),
            "x: '99999999999999999999' is not a whole number in 0..9");
  for (const char* bad : {"", "-", "+3", "3.0", "1e3", " 3", "0x10"})
    EXPECT_EQ(message([&] { parseWhole(bad, "x", -1000, 1000); }),
              "x: '" + std::string(bad) + "' is not a whole number in -1000..1000");
  const Size size = parseSize("640x480", "--size", 8192);
  EXPECT_EQ(size.width, 640);
  EXPECT_EQ(size.height, 480);
  // 4294967360 is 2^32 + 64: a 32-bit reading would make it 64.
  EXPECT_EQ(message([] { parseSize("4294967360x48", "--size", 8192); }),
            "--size: '4294967360x48' is not WIDTHxHEIGHT with sides of 1..8192 pixels");
  for (const char* bad : {"0x480", "640x", "x480", "640x480x2", "-640x480", "640 x 480", "8193x2"})
    EXPECT_NE(message([&] { parseSize(bad, "--size", 8192); }), "no error") << bad;
}

TEST(Text, FilesAreReadUnderALimit) {
  const auto path = (std::filesystem::temp_directory_path() / ("phonoscope_text_" + std::to_string(::getpid()))).string();
  std::ofstream(path) << std::string(2000, 'x');
  EXPECT_EQ(readTextFile(path).size(), 2000u);
  EXPECT_EQ(message([&] { readTextFile(path, "manifest", 1024); }),
            path + ": larger than 1024 bytes (the limit for a manifest)");
  std::filesystem::remove(path);
  EXPECT_EQ(message([&] { readTextFile(path); }), path + ": no such file");
  EXPECT_EQ(message([] { readTextFile("/"); }), "/: is not a file");
}

TEST(Text, AValueThatLooksLikeAMissingFileIsAnError) {
  EXPECT_EQ(textOrFile("bin blue at f two now"), "bin blue at f two now");
  EXPECT_EQ(textOrFile("hello"), "hello");  // one word of text
  EXPECT_EQ(message([] { textOrFile("tt.txt"); }),
            "tt.txt: file not found (give the text itself, in quotes, or a file that exists)");
  EXPECT_THROW(textOrFile("/nonexistent/line"), std::runtime_error);
  const auto path = (std::filesystem::temp_directory_path() / ("phonoscope_line_" + std::to_string(::getpid()) + ".txt")).string();
  std::ofstream(path) << "say it";
  EXPECT_EQ(textOrFile(path), "say it");
  std::filesystem::remove(path);
}
