// Phoneme timing readers: TSV, Praat TextGrid (long and short text formats, UTF-16),
// Rhubarb JSON; bad timings are rejected naming the file and line.
#include "speechmap/phonemes.h"
#include "error_of.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <unistd.h>

namespace sm = phonoscope::speechmap;

namespace {

// The same two-tier grid in both of Praat's text formats.
const char* kLongGrid = R"(File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0 
xmax = 1.2 
tiers? <exists> 
size = 2 
item []: 
    item [1]:
        class = "IntervalTier" 
        name = "words" 
        xmin = 0 
        xmax = 1.2 
        intervals: size = 3 
        intervals [1]:
            xmin = 0 
            xmax = 0.3 
            text = "" 
        intervals [2]:
            xmin = 0.3 
            xmax = 0.8 
            text = "bin" 
        intervals [3]:
            xmin = 0.8 
            xmax = 1.2 
            text = "" 
    item [2]:
        class = "IntervalTier" 
        name = "phones" 
        xmin = 0 
        xmax = 1.2 
        intervals: size = 5 
        intervals [1]:
            xmin = 0 
            xmax = 0.3 
            text = "sil" 
        intervals [2]:
            xmin = 0.3 
            xmax = 0.42 
            text = "B" 
        intervals [3]:
            xmin = 0.42 
            xmax = 0.61 
            text = "IH1" 
        intervals [4]:
            xmin = 0.61 
            xmax = 0.8 
            text = "N" 
        intervals [5]:
            xmin = 0.8 
            xmax = 1.2 
            text = "" 
)";

const char* kShortGrid = R"(File type = "ooTextFile"
Object class = "TextGrid"

0
1.2
<exists>
2
"IntervalTier"
"words"
0
1.2
3
0
0.3
""
0.3
0.8
"bin"
0.8
1.2
""
"IntervalTier"
"phones"
0
1.2
5
0
0.3
"sil"
0.3
0.42
"B"
0.42
0.61
"IH1"
0.61
0.8
"N"
0.8
1.2
""
)";

void expectBin(const std::vector<sm::PhoneInterval>& phones) {
  ASSERT_EQ(phones.size(), 3u);
  EXPECT_EQ(phones[0].phone, "B");
  EXPECT_EQ(phones[1].phone, "IH1");
  EXPECT_EQ(phones[2].phone, "N");
  EXPECT_DOUBLE_EQ(phones[0].start_s, 0.3);
  EXPECT_DOUBLE_EQ(phones[1].start_s, 0.42);
  EXPECT_DOUBLE_EQ(phones[2].end_s, 0.8);
  for (const auto& p : phones) EXPECT_EQ(p.word, "bin");
}

std::string utf16le(const std::string& ascii) {
  std::string out("\xFF\xFE", 2);
  for (char c : ascii) {
    out += c;
    out += '\0';
  }
  return out;
}
}  // namespace

TEST(PhoneTsv, ReadsColumnsSkipsHeaderSilenceAndComments) {
  auto phones = sm::parsePhoneTsv(
      "start\tend\tphone\n# made by hand\n0.00\t0.30\tsil\n0.30\t0.42\tB\tbin\n"
      "0.42 0.61 IH1 bin\n\n0.61\t0.80\tN\tbin\n",
      "p.tsv");
  ASSERT_EQ(phones.size(), 3u);
  EXPECT_EQ(phones[0].phone, "B");
  EXPECT_EQ(phones[1].word, "bin");
  EXPECT_DOUBLE_EQ(phones[2].start_s, 0.61);
}

TEST(PhoneTsv, RejectsOverlapNegativeAndReversedTimesNamingTheLine) {
  EXPECT_EQ(errorOf([] { sm::parsePhoneTsv("0 0.3 B\n0.25 0.5 IH\n", "p.tsv"); }),
            "p.tsv:2: starts at 0.250 s, before the previous interval ends (0.300 s)");
  EXPECT_EQ(errorOf([] { sm::parsePhoneTsv("-0.1 0.3 B\n", "p.tsv"); }),
            "p.tsv:1: negative time");
  EXPECT_EQ(errorOf([] { sm::parsePhoneTsv("0.5 0.3 B\n", "p.tsv"); }),
            "p.tsv:1: ends (0.300 s) before it starts (0.500 s)");
  EXPECT_EQ(errorOf([] { sm::parsePhoneTsv("0 0.3 sil\n0.2 0.5 B\n", "p.tsv"); }),
            "p.tsv:2: starts at 0.200 s, before the previous interval ends (0.300 s)")
      << "silences take part in the overlap check";
  EXPECT_EQ(errorOf([] { sm::parsePhoneTsv("0 0.3\n", "p.tsv"); }),
            "p.tsv:1: expected START_S END_S PHONE [WORD]");
  EXPECT_EQ(errorOf([] { sm::parsePhoneTsv("0 x B\n", "p.tsv"); }), "p.tsv:1: bad number 'x'");
}

TEST(TextGrid, LongAndShortFormatsGiveTheSamePhonesWithWords) {
  expectBin(sm::parseTextGrid(kLongGrid, "long.TextGrid"));
  expectBin(sm::parseTextGrid(kShortGrid, "short.TextGrid"));
  expectBin(sm::parseTextGrid(utf16le(kLongGrid), "utf16.TextGrid"));
}

TEST(TextGrid, TierCanBeNamed) {
  auto words = sm::parseTextGrid(kLongGrid, "g", "words");
  ASSERT_EQ(words.size(), 1u);
  EXPECT_EQ(words[0].phone, "bin");
  EXPECT_EQ(errorOf([] { sm::parseTextGrid(kLongGrid, "g", "tones"); }),
            "g: no interval tier named 'tones'");
}

TEST(TextGrid, OverlapNamesTheLine) {
  std::string grid = kLongGrid;
  const std::size_t at = grid.find("xmin = 0.42");
  grid.replace(at, 11, "xmin = 0.40");  // IH1 starts inside B
  const int line = 1 + int(std::count(grid.begin(), grid.begin() + at, '\n'));
  const std::string message = errorOf([&] { sm::parseTextGrid(grid, "o.TextGrid"); });
  EXPECT_EQ(message, "o.TextGrid:" + std::to_string(line) + ": starts at 0.400 s, before the previous interval ends (0.420 s)");
  EXPECT_EQ(errorOf([] { sm::parseTextGrid("File type = \"ooTextFile\"\nObject class = \"Pitch\"\n", "x"); }),
            "x: not a TextGrid");
  EXPECT_EQ(errorOf([] { sm::parseTextGrid("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n", "x"); }),
            "x: file ends early (expected xmax)");
}

// A count of -1 or 1e999 once read as an empty tier, and the file as good.
TEST(TextGrid, CountsMustBeWholeAndNoMoreThanWhatFollows) {
  const std::string head = "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n";
  const std::string tier = "\"IntervalTier\"\n\"phones\"\n0\n1\n";
  for (const char* count : {"-1", "1e999", "1.5", "4"})
    EXPECT_EQ(errorOf([&] { sm::parseTextGrid(head + "1\n" + tier + count + "\n0\n1\n\"B\"\n", "c.TextGrid"); }),
              "c.TextGrid:11: expected interval count (a whole number of at most 3, the items that follow)")
        << count;
  EXPECT_EQ(errorOf([&] { sm::parseTextGrid(head + "1e999\n" + tier, "c.TextGrid"); }),
            "c.TextGrid:6: expected tier count (a whole number of at most 4, the items that follow)");
  EXPECT_EQ(sm::parseTextGrid(head + "1\n" + tier + "1\n0\n1\n\"B\"\n", "c.TextGrid").size(), 1u);
}

TEST(PhoneTimings, TextThatIsNotUtf8IsRefusedOnReading) {
  EXPECT_EQ(errorOf([] { sm::parsePhoneTsv("0 0.3 B b\xFFn\n", "p.tsv"); }), "p.tsv: not UTF-8 text");
  std::string grid = kLongGrid;
  grid.replace(grid.find("\"bin\""), 5, "\"b\xC0n\"");
  EXPECT_EQ(errorOf([&] { sm::parseTextGrid(grid, "w.TextGrid"); }), "w.TextGrid: not UTF-8 text");
  EXPECT_EQ(errorOf([] { sm::parseTextGrid(std::string("\xFF\xFE\x00\xDC", 4), "u.TextGrid"); }),
            "u.TextGrid: not UTF-8 text");  // a lone low surrogate in UTF-16
}

TEST(Rhubarb, CuesBecomeShapePhonesAndIdleIsRest) {
  auto phones = sm::parseRhubarbJson(R"({"metadata":{"soundFile":"a.wav","duration":0.6},
    "mouthCues":[{"start":0.00,"end":0.10,"value":"X"},{"start":0.10,"end":0.25,"value":"A"},
                 {"start":0.25,"end":0.40,"value":"D"},{"start":0.40,"end":0.60,"value":"X"}]})",
                                     "r.json");
  ASSERT_EQ(phones.size(), 2u);
  EXPECT_EQ(phones[0].phone, "rhubarb:A");
  EXPECT_EQ(phones[1].phone, "rhubarb:D");
  EXPECT_DOUBLE_EQ(phones[1].end_s, 0.40);
  EXPECT_EQ(errorOf([] { sm::parseRhubarbJson(R"({"mouthCues":[{"start":0,"end":0.1,"value":"Q"}]})", "r.json"); }),
            "r.json: mouthCues[0]: unknown mouth shape 'Q' (A-H or X)");
  EXPECT_EQ(errorOf([] { sm::parseRhubarbJson(R"({"mouthCues":[{"start":0,"end":0.3,"value":"A"},{"start":0.2,"end":0.4,"value":"B"}]})", "r.json"); }),
            "r.json: mouthCues[1]: starts at 0.200 s, before the previous interval ends (0.300 s)");
  EXPECT_EQ(errorOf([] { sm::parseRhubarbJson(R"({"cues":[]})", "r.json"); }),
            "r.json: no 'mouthCues' list (not Rhubarb JSON)");
}

TEST(PhoneFile, KindIsToldByContent) {
  auto dir = std::filesystem::temp_directory_path() / ("phonoscope_phones_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string(), std::ios::binary) << text;
    return (dir / name).string();
  };
  expectBin(sm::readPhoneFile(write("a.txt", kShortGrid)));
  EXPECT_EQ(sm::readPhoneFile(write("b.txt", R"({"mouthCues":[{"start":0,"end":0.2,"value":"F"}]})"))[0].phone,
            "rhubarb:F");
  EXPECT_EQ(sm::readPhoneFile(write("c.txt", "0 0.2 M\n"))[0].phone, "M");
  EXPECT_EQ(errorOf([&] { sm::readPhoneFile((dir / "missing.tsv").string()); }),
            (dir / "missing.tsv").string() + ": no such file");
  std::filesystem::remove_all(dir);
}

TEST(PhoneFile, SilenceLabels) {
  for (const char* s : {"", "sil", "SIL", "sp", "spn", "<sil>", "[NOISE]", "+SPN+", "pau"})
    EXPECT_TRUE(sm::isSilenceLabel(s)) << s;
  for (const char* s : {"B", "AA1", "rhubarb:A", "closed"}) EXPECT_FALSE(sm::isSilenceLabel(s)) << s;
}
