// The batch manifest reader: CSV (quotes, commas and newlines in fields, line numbers) and
// JSON lines read to the same requests, defaults and ids, every kind of bad row reported
// with its number while the good rows stay, header errors, and shards that cover the rows.
#include "batch/batch.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace phonoscope::batch;

namespace {

struct Folder {
  fs::path path;
  ~Folder() { fs::remove_all(path); }
};

fs::path folder() {
  static const Folder dir{[] {
    fs::path d = fs::temp_directory_path() / ("phonoscope_manifest_" + std::to_string(::getpid()));
    fs::create_directories(d / "clips");
    std::ofstream(d / "clips" / "a.wav") << "not read here";
    std::ofstream(d / "clips" / "b.wav") << "not read here";
    std::ofstream(d / "clips" / "a.mpg") << "not read here";
    std::ofstream(d / "clips" / "a.txt") << "  Bin blue at F two now.\n";
    return d;
  }()};
  return dir.path;
}

std::string manifest(const std::string& name, const std::string& text) {
  const fs::path p = folder() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::vector<ManifestRow> read(const std::string& name, const std::string& text, ManifestOptions options = {}) {
  return readManifest(manifest(name, text), options);
}

// The error of each bad row by number, "" for a good row.
std::vector<std::string> errors(const std::vector<ManifestRow>& rows) {
  std::vector<std::string> e;
  for (const ManifestRow& r : rows) e.push_back(r.clip ? "" : r.error);
  return e;
}

}  // namespace

TEST(BatchManifest, CsvFieldsWithQuotesCommasAndNewlines) {
  auto rows = read("quotes.csv",
                   "id,audio,transcript,caption,silent\n"
                   "one,clips/a.wav,\"bin blue, at f two now\",\"say \"\"bin\"\"\nthen blue\",yes\r\n"
                   "\n"
                   "two , clips/b.wav ,clips/a.txt,  plain  ,\n");
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_TRUE(rows[0].clip) << rows[0].error;
  ASSERT_TRUE(rows[1].clip) << rows[1].error;
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[1].line, 5);  // after a two-line record and a blank line
  EXPECT_EQ(rows[0].clip->transcript, "bin blue, at f two now");
  EXPECT_EQ(rows[0].clip->caption, "say \"bin\"\nthen blue");
  EXPECT_TRUE(rows[0].clip->silent);
  EXPECT_EQ(rows[1].clip->id, "two");
  EXPECT_EQ(rows[1].clip->caption, "plain");
  EXPECT_FALSE(rows[1].clip->silent);
  EXPECT_EQ(rows[1].clip->transcript, "Bin blue at F two now.");  // read from the file
  EXPECT_EQ(rows[1].clip->audio, "clips/b.wav");
  EXPECT_EQ(rows[1].clip->audio_path, folder() / "clips" / "b.wav");  // relative to the manifest
}

TEST(BatchManifest, JsonLinesReadToTheSameRequestsAsCsv) {
  auto csv = read("same.csv",
                  "audio,transcript,view,size,fps,silent,speed,caption\n"
                  "clips/a.wav,bin blue,side,320x240,30,true,0.5,hello\n"
                  "clips/b.wav,lay red,,,,,,\n");
  auto jsonl = read("same.jsonl",
                    "{\"audio\":\"clips/a.wav\",\"transcript\":\"bin blue\",\"view\":\"side\",\"size\":\"320x240\","
                    "\"fps\":30,\"silent\":true,\"speed\":0.5,\"caption\":\"hello\"}\n"
                    "\n"
                    "{\"audio\":\"clips/b.wav\",\"transcript\":\"lay red\",\"view\":null}\n");
  ASSERT_EQ(csv.size(), 2u);
  ASSERT_EQ(jsonl.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(csv[i].clip) << csv[i].error;
    ASSERT_TRUE(jsonl[i].clip) << jsonl[i].error;
    EXPECT_EQ(requestJson(*csv[i].clip), requestJson(*jsonl[i].clip)) << "row " << i + 1;
    EXPECT_EQ(csv[i].clip->id, jsonl[i].clip->id);
  }
  EXPECT_EQ(jsonl[1].line, 3);
  EXPECT_EQ(csv[0].clip->fps, 30);
  EXPECT_EQ(csv[0].clip->speed, 0.5);
}

TEST(BatchManifest, EmptyColumnsTakeTheDefaultsAndIdsTheRowNumber) {
  ManifestOptions defaults;
  defaults.view = "mouth", defaults.size = "160x120", defaults.fps = 24;
  auto rows = read("defaults.csv", "audio,transcript,id\nclips/a.wav,bin,\nclips/b.wav,blue,\n", defaults);
  ASSERT_EQ(rows.size(), 2u);
  for (const ManifestRow& r : rows) {
    ASSERT_TRUE(r.clip) << r.error;
    EXPECT_EQ(r.clip->view, "mouth");
    EXPECT_EQ(r.clip->size, "160x120");
    EXPECT_EQ(r.clip->fps, 24);
    EXPECT_EQ(r.clip->speed, 1);
  }
  EXPECT_EQ(rows[0].clip->id, "0001");
  EXPECT_EQ(rows[1].clip->id, "0002");
}

TEST(BatchManifest, BadRowsAreKeptWithTheirProblemAndTheOthersRead) {
  auto rows = read("bad.csv",
                   "id,audio,transcript,video,view,size,fps,silent,speed\n"
                   "ok,clips/a.wav,bin blue,,,,,,\n"                 // 1
                   ",clips/missing.wav,bin blue,,,,,,\n"             // 2
                   ",clips/a.wav,bin blue,,sideways,,,,\n"           // 3
                   ",clips/a.wav,bin blue,,,161x120,,,\n"            // 4
                   ",clips/a.wav,bin blue,,,big,,,\n"                // 5
                   ",clips/a.wav,bin blue,,,,0,,\n"                  // 6
                   ",clips/a.wav,bin blue,,,,25fps,,\n"              // 7
                   ",clips/a.wav,bin blue,,,,,maybe,\n"              // 8
                   ",clips/a.wav,bin blue,,,,,,30\n"                 // 9
                   ",clips/a.wav,,,,,,,\n"                           // 10
                   ",,bin blue,,,,,,\n"                              // 11
                   "ok,clips/b.wav,bin blue,,,,,,\n"                 // 12
                   "a/b,clips/b.wav,bin blue,,,,,,\n"                // 13
                   ",clips/a.wav,bin blue\n"                         // 14
                   ",clips/a.wav,bin blue,clips/a.mpg,,,,,\n"        // 15: a video row
                   ",clips/a.wav,\"...\",,,,,,\n"                    // 16
                   "fine,clips/b.wav,lay red,,,,,,\n"                // 17
                   ",clips/a.wav,clips/none.txt,,,,,,\n");           // 18
  ASSERT_EQ(rows.size(), 18u);
  const std::vector<std::string> e = errors(rows);
  EXPECT_EQ(e[0], "");
  EXPECT_EQ(e[1], "clips/missing.wav: audio not found");
  EXPECT_NE(e[2].find("unknown view 'sideways'"), std::string::npos) << e[2];
  EXPECT_NE(e[3].find("even width and height"), std::string::npos) << e[3];
  EXPECT_NE(e[4].find("size"), std::string::npos) << e[4];
  EXPECT_EQ(e[5], "fps '0': give a number in (0, 1000]");
  EXPECT_EQ(e[6], "fps '25fps': give a number in (0, 1000]");
  EXPECT_EQ(e[7], "silent 'maybe': give true or false");
  EXPECT_EQ(e[8], "speed '30': give a number in 0.05..20");
  EXPECT_EQ(e[9], "give a transcript or a video");
  EXPECT_EQ(e[10], "no audio");
  EXPECT_EQ(e[11], "id 'ok' is row 1's too");
  EXPECT_NE(e[12].find("id 'a/b'"), std::string::npos) << e[12];
  EXPECT_EQ(e[13], "3 fields, the header has 9");
  EXPECT_EQ(e[14], "");
  EXPECT_EQ(rows[14].clip->video_path, folder() / "clips" / "a.mpg");
  EXPECT_EQ(e[15], "transcript '...' has no words");
  EXPECT_EQ(e[16], "");
  EXPECT_EQ(rows[16].clip->id, "fine");
  EXPECT_EQ(e[17], "clips/none.txt: transcript file not found");
  EXPECT_EQ(rowLabel(rows[13]), "row 14 (line 15)");
}

TEST(BatchManifest, VideoRowsNameTheirVideo) {
  ManifestOptions options;
  auto rows = read("video.csv", "audio,video\nclips/a.wav,clips/a.mpg\nclips/a.wav,clips/none.mpg\n", options);
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_TRUE(rows[0].clip) << rows[0].error;
  EXPECT_EQ(rows[0].clip->video_path, folder() / "clips" / "a.mpg");
  EXPECT_EQ(rows[0].clip->transcript, "");
  EXPECT_EQ(rows[1].error, "clips/none.mpg: video not found");
}

TEST(BatchManifest, BadJsonLinesAreBadRows) {
  auto rows = read("bad.jsonl",
                   "{\"audio\":\"clips/a.wav\",\"transcript\":\"bin\"}\n"
                   "{\"audio\":\"clips/a.wav\",\"transcript\":\"bin\"\n"
                   "[1,2]\n"
                   "{\"audio\":\"clips/a.wav\",\"transcript\":\"bin\",\"colour\":\"red\"}\n"
                   "{\"audio\":\"clips/a.wav\",\"transcript\":[\"bin\"]}\n"
                   "{\"audio\":\"clips/b.wav\",\"transcript\":\"blue\"}\n");
  const std::vector<std::string> e = errors(rows);
  ASSERT_EQ(e.size(), 6u);
  EXPECT_EQ(e[0], "");
  EXPECT_EQ(e[1], "not a JSON object");
  EXPECT_EQ(e[2], "not a JSON object");
  EXPECT_NE(e[3].find("unknown key 'colour'"), std::string::npos) << e[3];
  EXPECT_EQ(e[4], "transcript: give a string, number, boolean or null");
  EXPECT_EQ(e[5], "");
  EXPECT_EQ(rows[5].clip->id, "0006");
}

TEST(BatchManifest, BadHeaderOrFileStopsTheWholeManifest) {
  auto problem = [](const std::string& name, const std::string& text) {
    try {
      read(name, text);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string base = (folder() / "").string();
  EXPECT_EQ(problem("h1.csv", "audio,colour\nclips/a.wav,red\n"),
            base + "h1.csv: unknown column 'colour' (columns: id, audio, transcript, video, view, size, fps, silent, "
                   "caption, speed, mouth_crop, shading, background, identity, variation, character)");
  EXPECT_NE(problem("h2.csv", "transcript\nbin\n").find("h2.csv: no audio column"), std::string::npos);
  EXPECT_EQ(problem("h3.csv", "audio,audio\na,b\n"), base + "h3.csv: column 'audio' given twice");
  EXPECT_EQ(problem("h4.csv", "audio,transcript\nclips/a.wav,\"bin\nblue\n"), base + "h4.csv:2: quote never closed");
  EXPECT_EQ(problem("h5.csv", ""), base + "h5.csv: no header line (columns: id, audio, transcript, video, view, "
                                          "size, fps, silent, caption, speed, mouth_crop, shading, background, "
                                          "identity, variation, character)");
  EXPECT_THROW(readManifest((folder() / "none.csv").string(), {}), std::runtime_error);
}

TEST(BatchManifest, EveryRowIsInExactlyOneShard) {
  for (int count = 1; count <= 7; ++count)
    for (int row = 1; row <= 50; ++row) {
      int shards = 0;
      for (int index = 0; index < count; ++index) shards += inShard(row, {index, count});
      EXPECT_EQ(shards, 1) << "row " << row << " of " << count << " shards";
    }
  // Neighbouring rows go to different shards, so every shard gets a fair share.
  EXPECT_TRUE(inShard(1, {0, 3}) && inShard(2, {1, 3}) && inShard(3, {2, 3}) && inShard(4, {0, 3}));
}

TEST(BatchManifest, ShardText) {
  EXPECT_EQ(parseShard("3/16").index, 3);
  EXPECT_EQ(parseShard("3/16").count, 16);
  EXPECT_EQ(parseShard("0/1").count, 1);
  for (const char* bad : {"16/16", "-1/4", "1/0", "1", "1/2/3", "a/b", "1/2x", ""})
    EXPECT_THROW(parseShard(bad), std::runtime_error) << bad;
}

// A row's character file (phonoscope rig) is a manifest path like the others: inside the
// manifest's folder, and it must be there.
TEST(BatchManifest, ACharacterColumnNamesAFileInsideTheManifestsFolder) {
  const fs::path outside = fs::temp_directory_path() / ("phonoscope_manifest_character_" + std::to_string(::getpid()));
  fs::create_directories(outside);
  std::ofstream(outside / "c.json") << "{}";
  std::ofstream(folder() / "clips" / "c.json") << "{}";
  const std::string up = "../" + outside.filename().string() + "/c.json";
  auto rows = read("characters.csv", "audio,transcript,character\nclips/a.wav,bin,clips/c.json\nclips/a.wav,bin," + up +
                                         "\nclips/a.wav,bin,clips/none.json\n");
  const std::vector<std::string> e = errors(rows);
  ASSERT_EQ(e.size(), 3u);
  ASSERT_EQ(e[0], "");
  EXPECT_EQ(rows[0].clip->character, "clips/c.json");
  EXPECT_EQ(rows[0].clip->character_path, fs::absolute(folder() / "clips" / "c.json").lexically_normal());
  EXPECT_EQ(e[1], up + ": character outside the manifest's folder (--allow-inputs-under allows a folder)");
  EXPECT_NE(e[2].find("clips/none.json"), std::string::npos) << e[2];
  EXPECT_EQ(requestJson(*rows[0].clip)["character"], "clips/c.json");
}

// A manifest names inputs inside its own folder: absolute paths, ../ and links out of it
// are refused unless --allow-inputs-under names the folder they are in. A transcript is
// read from a file only when it names a .txt file, else it is the text itself.
TEST(BatchManifest, RowsReadOnlyInsideTheManifestsFolder) {
  const fs::path outside = fs::temp_directory_path() / ("phonoscope_manifest_outside_" + std::to_string(::getpid()));
  fs::create_directories(outside);
  std::ofstream(outside / "o.wav") << "not read here";
  std::ofstream(outside / "o.txt") << "secret words";
  const fs::path link = folder() / "clips" / "link.wav";
  fs::remove(link);
  fs::create_symlink(outside / "o.wav", link);
  const std::string o = outside.string(), up = "../" + outside.filename().string();
  const std::string csv = "audio,transcript\n" + o + "/o.wav,bin\n" + up + "/o.wav,bin\nclips/link.wav,bin\n" +
                          "clips/a.wav," + o + "/o.txt\nclips/a.wav," + up + "/o.txt\n" +
                          "clips/a.wav,/etc/hostname\nclips/a.wav,clips/a.mpg\n";
  const std::string refused = ": audio outside the manifest's folder (--allow-inputs-under allows a folder)";
  auto rows = read("confined.csv", csv);
  std::vector<std::string> e = errors(rows);
  ASSERT_EQ(e.size(), 7u);
  EXPECT_EQ(e[0], o + "/o.wav" + refused);
  EXPECT_EQ(e[1], up + "/o.wav" + refused);
  EXPECT_EQ(e[2], "clips/link.wav" + refused);
  EXPECT_EQ(e[3], o + "/o.txt: transcript file outside the manifest's folder (--allow-inputs-under allows a folder)");
  EXPECT_EQ(e[4], up + "/o.txt: transcript file outside the manifest's folder (--allow-inputs-under allows a folder)");
  ASSERT_EQ(e[5], "");
  EXPECT_EQ(rows[5].clip->transcript, "/etc/hostname");  // words, not a file to read
  ASSERT_EQ(e[6], "");
  EXPECT_EQ(rows[6].clip->transcript, "clips/a.mpg");

  ManifestOptions allowed;
  allowed.input_folders = {outside};
  rows = read("confined.csv", csv, allowed);
  e = errors(rows);
  EXPECT_EQ(e, std::vector<std::string>(7, ""));
  EXPECT_EQ(rows[3].clip->transcript, "secret words");
  allowed.input_folders = {outside / "none"};
  EXPECT_THROW(read("confined.csv", csv, allowed), std::runtime_error);
  fs::remove(link);
  fs::remove_all(outside);
}

// Text that is not UTF-8 fails the row as it is read, not the JSON writer after the work.
TEST(BatchManifest, TextThatIsNotUtf8OrTooLongIsABadRow) {
  std::ofstream(folder() / "clips" / "latin1.txt") << "caf\xE9";
  auto rows = read("utf8.csv", "audio,transcript,caption\n"
                               "clips/a.wav,bin,caf\xC3\n"
                               "clips/a.wav,b\xFFn,\n"
                               "clips/a\xFF.wav,bin,\n"
                               "clips/a.wav,clips/latin1.txt,\n"
                               "clips/a.wav,bin," + std::string(1001, 'c') + "\n"
                               "clips/a.wav,bin " + std::string(101, 'n') + ",\n");
  EXPECT_EQ(errors(rows), (std::vector<std::string>{
                              "caption: not UTF-8 text", "transcript: not UTF-8 text", "audio: not UTF-8 text",
                              "clips/latin1.txt: not UTF-8 text",
                              "caption: more than 1000 characters, the limit of a caption or label",
                              "transcript: word 'nnnnnnnnnnnnnnnnnnnn...' has more than 100 letters, the limit of a word"}));
}

// A name is the whole of the field: a NUL in it (CSV bytes, or \u0000 in JSON) does not cut
// it short to name another file (the fuzzer's crash: the message was cut at the NUL).
TEST(BatchManifest, FileNamesWithANulByteAreBadRows) {
  const std::string nul(1, '\0');
  auto rows = read("nul.csv", "audio,transcript,video\n"
                              "clips/a.wav" + nul + "x,bin,\n"
                              "clips/a.wav,clips/a" + nul + ".txt,\n"
                              "clips/a.wav,bin,clips/a.mpg" + nul + "\n");
  EXPECT_EQ(errors(rows), (std::vector<std::string>{"audio: the name holds a NUL byte",
                                                    "transcript file: the name holds a NUL byte",
                                                    "video: the name holds a NUL byte"}));
  rows = read("nul.jsonl", R"({"audio":"clips/a.wav\u0000x","transcript":"bin"})" "\n");
  EXPECT_EQ(errors(rows), std::vector<std::string>{"audio: the name holds a NUL byte"});
}

TEST(BatchManifest, LookColumnsAreReadAndBadOnesAreBadRows) {
  auto rows = read("looks.csv",
                   "audio,transcript,identity,variation,shading,background\n"
                   "clips/a.wav,bin,17,999999999999999999,gouraud,#204060\n"  // 1
                   "clips/a.wav,bin,,,,\n"                                     // 2: the defaults
                   "clips/a.wav,bin,x,,,\n"                                    // 3
                   "clips/a.wav,bin,-2,,,\n"                                   // 4
                   "clips/a.wav,bin,,1.5,,\n"                                  // 5
                   "clips/a.wav,bin,,1000000000000000000,,\n"                  // 6
                   "clips/a.wav,bin,,,flat,\n"                                 // 7
                   "clips/a.wav,bin,,,,red\n");                                // 8
  ASSERT_EQ(rows.size(), 8u);
  const std::vector<std::string> e = errors(rows);
  ASSERT_EQ(e[0], "");
  EXPECT_EQ(rows[0].clip->identity, 17u);
  EXPECT_EQ(rows[0].clip->variation, 999999999999999999u);
  EXPECT_EQ(rows[0].clip->shading, "gouraud");
  EXPECT_EQ(rows[0].clip->background, "#204060");
  const nlohmann::json request = requestJson(*rows[0].clip);
  EXPECT_EQ(request["identity"], 17);
  EXPECT_EQ(request["variation"], 999999999999999999u);
  EXPECT_EQ(request["shading"], "gouraud");
  ASSERT_EQ(e[1], "");
  EXPECT_EQ(rows[1].clip->identity, 0u);
  EXPECT_EQ(rows[1].clip->variation, 0u);
  // A row without the new columns asks for what it asked before they existed.
  for (const char* key : {"identity", "variation", "shading", "background"})
    EXPECT_FALSE(requestJson(*rows[1].clip).contains(key)) << key;
  EXPECT_EQ(e[2], "identity: 'x' is not a whole number in 0..999999999999999999");
  EXPECT_EQ(e[3], "identity: '-2' is not a whole number in 0..999999999999999999");
  EXPECT_EQ(e[4], "variation: '1.5' is not a whole number in 0..999999999999999999");
  EXPECT_EQ(e[5], "variation: '1000000000000000000' is not a whole number in 0..999999999999999999");
  EXPECT_EQ(e[6], "shading: unknown shading 'flat' (phong, gouraud)");
  EXPECT_EQ(e[7], "background: colour 'red' is not #RRGGBB or R,G,B in 0..1");
}

TEST(BatchManifest, JsonLinesSeedsAreWholeNumbers) {
  auto rows = read("looks.jsonl",
                   "{\"audio\":\"clips/a.wav\",\"transcript\":\"bin\",\"identity\":42,\"variation\":\"7\"}\n"
                   "{\"audio\":\"clips/a.wav\",\"transcript\":\"bin\",\"identity\":4.2}\n"
                   "{\"audio\":\"clips/a.wav\",\"transcript\":\"bin\",\"variation\":true}\n");
  ASSERT_EQ(rows.size(), 3u);
  ASSERT_TRUE(rows[0].clip) << rows[0].error;
  EXPECT_EQ(rows[0].clip->identity, 42u);
  EXPECT_EQ(rows[0].clip->variation, 7u);
  EXPECT_EQ(rows[1].error, "identity: '4.2' is not a whole number in 0..999999999999999999");
  EXPECT_EQ(rows[2].error, "variation: 'true' is not a whole number in 0..999999999999999999");
}
