#include "synth_speech.h"

#include <espeak-ng/speak_lib.h>
#include <sndfile.h>

#include <cstring>
#include <stdexcept>

namespace phonoscope::audio::test {
namespace {

struct Collector {
  std::vector<short> pcm;
  std::vector<std::pair<std::string, int>> events;  // phoneme name, start sample
  std::vector<int> sentences;                       // start samples
  int end_sample = 0;
};
Collector* gCollector = nullptr;

int onSynth(short* wav, int count, espeak_EVENT* event) {
  if (wav && count > 0) gCollector->pcm.insert(gCollector->pcm.end(), wav, wav + count);
  for (; event && event->type != espeakEVENT_LIST_TERMINATED; ++event) {
    if (event->type == espeakEVENT_PHONEME) {
      char name[9] = {};
      std::memcpy(name, event->id.string, 8);
      gCollector->events.emplace_back(name, event->sample);
    }
    if (event->type == espeakEVENT_SENTENCE) gCollector->sentences.push_back(event->sample);
    if (event->type == espeakEVENT_END || event->type == espeakEVENT_MSG_TERMINATED)
      gCollector->end_sample = event->sample;
  }
  return 0;
}

int sampleRate() {
  static const int rate = [] {
    int r = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                              espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
    if (r <= 0) throw std::runtime_error("espeak-ng: cannot initialise");
    espeak_SetSynthCallback(onSynth);
    return r;
  }();
  return rate;
}

}  // namespace

bool Phone::vowel() const {
  return !name.empty() && std::strchr("aeiouAEIOUV03@", name[0]) != nullptr;
}

Speech synthesise(const std::string& text, const std::string& voice, int words_per_minute) {
  const int rate = sampleRate();
  if (espeak_SetVoiceByName(voice.c_str()) != EE_OK)
    throw std::runtime_error("espeak-ng: no voice " + voice);
  espeak_SetParameter(espeakRATE, words_per_minute, 0);
  Collector collector;
  gCollector = &collector;
  espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr,
               nullptr);
  espeak_Synchronize();
  gCollector = nullptr;

  Speech speech;
  speech.audio.rate_hz = rate;
  for (short s : collector.pcm) speech.audio.samples.push_back(s / 32768.0f);
  const auto& ev = collector.events;
  for (size_t i = 0; i < ev.size(); ++i) {
    int end = i + 1 < ev.size() ? ev[i + 1].second : collector.end_sample;
    speech.phones.push_back({ev[i].first, ev[i].second / double(rate), end / double(rate)});
  }
  for (int sample : collector.sentences) speech.sentence_starts_s.push_back(sample / double(rate));
  return speech;
}

int syllableCount(const std::string& text) {
  int count = 0;
  for (const Phone& p : synthesise(text).phones) count += p.vowel();
  return count;
}

void writeWav(const std::string& path, const Speech& speech) {
  SF_INFO info{};
  info.samplerate = static_cast<int>(speech.audio.rate_hz);
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (!file) throw std::runtime_error(path + ": cannot write");
  sf_write_float(file, speech.audio.samples.data(), speech.audio.samples.size());
  sf_close(file);
}

}  // namespace phonoscope::audio::test
