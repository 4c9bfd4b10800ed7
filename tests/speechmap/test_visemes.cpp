// The viseme table: the built-in table covers the recogniser's phone set, presets are
// tensions in range with the SPEC 6 ordering of mouth shapes, user tables are validated.
#include "speechmap/visemes.h"
#include "error_of.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace sm = phonoscope::speechmap;


TEST(Visemes, BuiltInTableCoversTheDictionaryPhoneSet) {
  std::ifstream dict("/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict");
  if (!dict) GTEST_SKIP() << "pocketsphinx-en-us dictionary not installed";
  const sm::VisemeTable& table = sm::defaultVisemeTable();
  std::set<std::string> phones;
  for (std::string line; std::getline(dict, line);) {
    std::istringstream f(line);
    std::string word, phone;
    f >> word;
    while (f >> phone) phones.insert(phone);
  }
  EXPECT_EQ(phones.size(), 39u) << "cmudict's ARPAbet set";
  for (const std::string& p : phones) EXPECT_FALSE(table.classOf(p).empty()) << p;
}

TEST(Visemes, LookupIgnoresStressAndCaseAndKnowsShapesAndClasses) {
  const sm::VisemeTable& t = sm::defaultVisemeTable();
  EXPECT_EQ(t.classOf("B"), "closed");
  EXPECT_EQ(t.classOf("aa1"), "open");
  EXPECT_EQ(t.classOf("UW0"), "rounded");
  EXPECT_EQ(t.classOf("rhubarb:A"), "closed");
  EXPECT_EQ(t.classOf("rhubarb:X"), "rest");
  EXPECT_EQ(t.classOf("teeth"), "teeth");
  EXPECT_EQ(t.classOf("QQ"), "");
  EXPECT_EQ(sm::unknownPhones({"B", "QQ", "AA1", "QQ", "zz"}, t),
            (std::vector<std::string>{"QQ", "zz"}));
}

TEST(Visemes, PresetsAreTensionsWithTheShapesOfSpec6) {
  const sm::VisemeTable& t = sm::defaultVisemeTable();
  ASSERT_EQ(t.parameters.size(), 11u);  // the jaw, seven muscles, the lower lip's tuck, the tongue's two
  for (const auto& [name, cls] : t.classes) {
    auto preset = t.preset(name);
    EXPECT_EQ(preset.size(), t.parameters.size());
    for (const auto& [p, v] : preset) {
      EXPECT_GE(v, 0.0) << name << " " << p;
      EXPECT_LE(v, 1.0) << name << " " << p;
    }
    EXPECT_DOUBLE_EQ(preset["risorius_l"], preset["risorius_r"]) << name << " is symmetric";
  }
  auto jaw = [&](const char* c) { return t.preset(c)["jaw"]; };
  auto oo = [&](const char* c) { return t.preset(c)["orbicularis_oris"]; };
  EXPECT_EQ(jaw("rest"), 0.0);
  EXPECT_EQ(jaw("closed"), 0.0);                // lips together
  EXPECT_GT(jaw("open"), jaw("spread"));        // Fromkin: /a/ opens more than /i/
  EXPECT_GT(jaw("open"), jaw("rounded"));
  EXPECT_GT(oo("rounded"), oo("open"));         // rounding is the sphincter
  EXPECT_GT(t.preset("spread")["risorius_l"], t.preset("rounded")["risorius_l"]);
  EXPECT_GT(t.classes.at("closed").dominance, t.classes.at("open").dominance);
  EXPECT_GT(t.preset("fv")["lower_lip_tuck"], 0.5);  // /f v/: the lower lip to the upper teeth
  EXPECT_EQ(t.preset("open")["lower_lip_tuck"], 0.0);
  for (const char* phone : {"L", "T", "D", "N"})  // the tip to the alveolar ridge
    EXPECT_GT(t.preset(t.classOf(phone))["tongue_tip_up"], 0.5) << phone;
  for (const char* phone : {"TH", "DH"}) {  // the tip between the teeth, the jaw parting them
    EXPECT_GT(t.preset(t.classOf(phone))["tongue_out"], 0.5) << phone;
    EXPECT_GT(t.preset(t.classOf(phone))["jaw"], 0.1) << phone;
  }
  for (const char* phone : {"S", "B", "AA", "UW"}) {
    EXPECT_EQ(t.preset(t.classOf(phone))["tongue_tip_up"], 0.0) << phone;
    EXPECT_EQ(t.preset(t.classOf(phone))["tongue_out"], 0.0) << phone;
  }
}

TEST(Visemes, BadTablesAreRejected) {
  auto load = [](const std::string& text) {
    return errorOf([&] { sm::parseVisemeTable(text, "v.json"); });
  };
  const std::string head = R"({"parameters":["jaw"],"classes":{"rest":{"tensions":{}})";
  EXPECT_EQ(load(head + R"(,"x":{"tensions":{"jaw":1.5}}}})"),
            "v.json: class 'x': jaw must be a tension in 0..1");
  EXPECT_EQ(load(head + R"(,"x":{"tensions":{"nose":0.5}}}})"),
            "v.json: class 'x': unknown parameter 'nose'");
  EXPECT_EQ(load(head + R"(},"phones":{"B":"closed"}})"),
            "v.json: phones 'B' names no known class");
  EXPECT_EQ(load(R"({"parameters":["jaw"],"classes":{"open":{"tensions":{}}}})"),
            "v.json: no 'rest' class");
  EXPECT_EQ(load("[1]"), "v.json: not a JSON viseme table");
  sm::VisemeTable ok = sm::parseVisemeTable(head + R"(},"phones":{"b":"rest"}})", "v.json");
  EXPECT_EQ(ok.classOf("B1"), "rest");
}
