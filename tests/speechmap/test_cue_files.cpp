// The mouth cues other lip-sync tools write, read as phones: Rhubarb Lip Sync's TSV and
// XML (as its exporters write them), Moho switch data (letters and Preston Blair's
// names), Papagayo projects (Preston Blair, Rhubarb and CMU phoneme sets, voices); the
// same cues in every format give the same phones; bad files name the file and line.
#include "speechmap/phonemes.h"
#include "error_of.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace sm = phonoscope::speechmap;

namespace {

// One sequence, X A D B F X (0.0-0.2-0.4-0.6-0.8-1.0-1.2 s), in each tool's own form.
const char* kTsv = "0.00\tX\n0.20\tA\n0.40\tD\n0.60\tB\n0.80\tF\n1.00\tX\n1.20\tX\n";
const char* kXml = R"(<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile>/home/a/dialogue.wav</soundFile>
    <duration>1.20</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.20">X</mouthCue>
    <mouthCue start="0.20" end="0.40">A</mouthCue>
    <mouthCue start="0.40" end="0.60">D</mouthCue>
    <mouthCue start="0.60" end="0.80">B</mouthCue>
    <mouthCue start="0.80" end="1.00">F</mouthCue>
    <mouthCue start="1.00" end="1.20">X</mouthCue>
  </mouthCues>
</rhubarbResult>
)";
// At 25 fps: 0.2 s is 5 frames; frames from 1.
const char* kMoho = "MohoSwitch1\n1 X\n6 A\n11 D\n16 B\n21 F\n26 X\n31 X\n";
const char* kMohoBlair = "MohoSwitch1\n1 rest\n6 MBP\n11 AI\n16 etc\n21 U\n26 rest\n31 rest\n";
// Papagayo at 25 fps, frames from 0: a word "map" of MBP AI, then "to" of etc U, each
// phoneme five frames; a second voice.
const char* kPgo =
    "lipsync version 1\n"
    "dialogue.wav\n25\n30\n2\n"
    "\tLead\n\tmap to\n\t1\n"
    "\t\tmap to\n\t\t5\n\t\t24\n\t\t2\n"
    "\t\t\tmap 5 14 2\n\t\t\t\t5 MBP\n\t\t\t\t10 AI\n"
    "\t\t\tto 15 24 2\n\t\t\t\t15 etc\n\t\t\t\t20 U\n"
    "\tEcho\n\tmap\n\t1\n"
    "\t\tmap\n\t\t0\n\t\t9\n\t\t1\n"
    "\t\t\tmap 0 9 2\n\t\t\t\t0 MBP\n\t\t\t\t5 rest\n";

void expectSequence(const std::vector<sm::PhoneInterval>& phones, const std::string& what) {
  ASSERT_EQ(phones.size(), 4u) << what;
  const char* shapes[] = {"rhubarb:A", "rhubarb:D", "rhubarb:B", "rhubarb:F"};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(phones[k].phone, shapes[k]) << what;
    EXPECT_NEAR(phones[k].start_s, 0.2 + 0.2 * k, 1e-9) << what;
    EXPECT_NEAR(phones[k].end_s, 0.4 + 0.2 * k, 1e-9) << what;
  }
}

}  // namespace

TEST(CueFiles, EveryToolsFormOfOneSequenceGivesTheSamePhones) {
  expectSequence(sm::parseRhubarbTsv(kTsv, "a.tsv"), "Rhubarb TSV");
  expectSequence(sm::parseRhubarbXml(kXml, "a.xml"), "Rhubarb XML");
  expectSequence(sm::parseMohoSwitch(kMoho, "a.dat", 25), "Moho");
  expectSequence(sm::parseMohoSwitch(kMohoBlair, "b.dat", 25), "Moho, Preston Blair names");
}

TEST(CueFiles, PrestonBlairNamesAreRhubarbsShapes) {
  // Each name in turn, one frame each at 25 fps; "rest" is silence, so it gives no phone.
  const std::vector<std::pair<std::string, char>> names = {{"MBP", 'A'}, {"etc", 'B'}, {"E", 'C'}, {"AI", 'D'},
                                                           {"O", 'E'},   {"U", 'F'},   {"WQ", 'F'}, {"FV", 'G'},
                                                           {"L", 'H'}};
  std::string blair = "MohoSwitch1\n", letters = "MohoSwitch1\n";
  for (std::size_t k = 0; k < names.size(); ++k) {
    blair += std::to_string(k + 1) + " " + names[k].first + "\n";
    letters += std::to_string(k + 1) + " " + std::string(1, names[k].second) + "\n";
  }
  const auto a = sm::parseMohoSwitch(blair + "10 rest\n", "pb.dat", 25), b = sm::parseMohoSwitch(letters, "l.dat", 25);
  ASSERT_EQ(a.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(a[k].phone, std::string("rhubarb:") + names[k].second) << names[k].first;
    EXPECT_EQ(b[k].phone, a[k].phone) << "E is the letter's own shape in a file of letters";
  }
  EXPECT_EQ(errorOf([] { sm::parseMohoSwitch("MohoSwitch1\n1 A\n3 MBP\n", "m.dat", 25); }),
            "m.dat: mixes Rhubarb's letters and Preston Blair's names");
}

TEST(CueFiles, PapagayoVoicesWordsAndPhonemeSets) {
  const auto lead = sm::parsePapagayo(kPgo, "p.pgo");
  ASSERT_EQ(lead.size(), 4u);
  EXPECT_EQ(lead[0].phone, "rhubarb:A");
  EXPECT_EQ(lead[1].phone, "rhubarb:D");
  EXPECT_EQ(lead[2].phone, "rhubarb:B");
  EXPECT_EQ(lead[3].phone, "rhubarb:F");
  EXPECT_DOUBLE_EQ(lead[0].start_s, 0.2);
  EXPECT_DOUBLE_EQ(lead[1].end_s, 0.6);  // the word's end frame 14 is its last
  EXPECT_DOUBLE_EQ(lead[3].end_s, 1.0);
  EXPECT_EQ(lead[0].word, "map");
  EXPECT_EQ(lead[3].word, "to");
  const auto echo = sm::parsePapagayo(kPgo, "p.pgo", "Echo");
  ASSERT_EQ(echo.size(), 1u);  // its rest is silence
  EXPECT_DOUBLE_EQ(echo[0].end_s, 0.2);
  EXPECT_EQ(errorOf([] { sm::parsePapagayo(kPgo, "p.pgo", "Choir"); }),
            "p.pgo: no voice named 'Choir' (voices: Lead, Echo)");

  // Papagayo-NG's CMU set: the labels are ARPAbet phones, B the consonant, not a shape.
  std::string cmu = kPgo;
  for (auto [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"5 MBP", "5 M"}, {"10 AI", "10 AE"}, {"15 etc", "15 T"}, {"20 U", "20 UW"}, {"0 MBP", "0 B"}})
    cmu.replace(cmu.find(from), from.size(), to);
  const auto phones = sm::parsePapagayo(cmu, "cmu.pgo");
  ASSERT_EQ(phones.size(), 4u);
  EXPECT_EQ(phones[0].phone, "M");
  EXPECT_EQ(phones[3].phone, "UW");
  EXPECT_EQ(sm::parsePapagayo(cmu, "cmu.pgo", "Echo")[0].phone, "B") << "the set is the whole file's";
}

TEST(CueFiles, BadFilesNameTheFileAndLine) {
  EXPECT_EQ(errorOf([] { sm::parseRhubarbTsv("0.00\tX\n0.20\tQ\n", "a.tsv"); }),
            "a.tsv:2: expected START<TAB>SHAPE (A-H or X)");
  EXPECT_EQ(errorOf([] { sm::parseRhubarbTsv("0.00\tA\n0.30\tB\n0.20\tX\n", "a.tsv"); }),
            "a.tsv:3: ends (0.200 s) before it starts (0.300 s)");
  EXPECT_EQ(errorOf([] { sm::parseRhubarbXml("<rhubarbResult><mouthCues>\n<mouthCue start=\"0\">A</mouthCue>", "a.xml"); }),
            "a.xml:2: mouthCue without the end attribute");
  EXPECT_EQ(errorOf([] { sm::parseRhubarbXml("<other/>", "a.xml"); }),
            "a.xml: no <rhubarbResult> element (not Rhubarb XML)");
  EXPECT_EQ(errorOf([] { sm::parseMohoSwitch("MohoSwitch1\n1 X\n5 smile\n", "a.dat", 24); }),
            "a.dat:3: unknown mouth shape 'smile' (A-H, X or Preston Blair's AI E O U etc L WQ MBP FV rest)");
  EXPECT_EQ(errorOf([] { sm::parseMohoSwitch("MohoSwitch1\n0 X\n", "a.dat", 24); }),
            "a.dat:2: frame 0 (frames count from 1)");
  EXPECT_EQ(errorOf([] { sm::parseMohoSwitch("1 X\n", "a.dat", 24); }), "a.dat:1: expected MohoSwitch1 (not Moho switch data)");
  EXPECT_EQ(errorOf([] { sm::parsePapagayo("lipsync version 1\ns.wav\n24\n", "p.pgo"); }),
            "p.pgo: file ends early (expected the duration in frames)");
  std::string bad = kPgo;
  bad.replace(bad.find("10 AI"), 5, "ten AI");
  EXPECT_EQ(errorOf([&] { sm::parsePapagayo(bad, "p.pgo"); }), "p.pgo:15: bad number 'ten'");
}

TEST(CueFiles, TheKindIsToldByContent) {
  auto dir = std::filesystem::temp_directory_path() / ("phonoscope_cues_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string(), std::ios::binary) << text;
    return (dir / name).string();
  };
  expectSequence(sm::readPhoneFile(write("1", kTsv)), "TSV");
  expectSequence(sm::readPhoneFile(write("2", kXml)), "XML");
  expectSequence(sm::readPhoneFile(write("3", kMoho)), "Moho");
  EXPECT_NEAR(sm::readPhoneFile(write("4", kMoho), "", 50)[0].start_s, 0.1, 1e-9);  // read at the rate given
  EXPECT_EQ(sm::readPhoneFile(write("5", kPgo))[0].phone, "rhubarb:A");
  EXPECT_EQ(sm::readPhoneFile(write("6", kPgo), "Echo").size(), 1u);
  EXPECT_EQ(sm::readPhoneFile(write("7", "0.1 0.2 M\n"))[0].phone, "M");  // still a phone TSV
  std::filesystem::remove_all(dir);
}
