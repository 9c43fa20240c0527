// SPDX-License-Identifier: GPL-3.0-or-later
#include "toon/speech/synthesizer.h"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cstring>
#include <mutex>

namespace toon::speech {
namespace {

// espeak-ng keeps all its state in globals: one lock for the process.
std::mutex g_lock;
bool g_ready = false;
std::string g_voice;  // the voice espeak has selected now

// What the synthesis callback fills, for the call in progress (under g_lock).
struct Collector {
  Utterance* utterance = nullptr;
  const ChunkSink* sink = nullptr;
  std::vector<PhonemeEvent> chunk_events;
  bool stopped = false;
};
Collector* g_collector = nullptr;

int onSynth(short* wav, int count, espeak_EVENT* events) {
  Collector& c = *g_collector;
  if (wav == nullptr) return 0;  // done
  const auto chunk_start = static_cast<int64_t>(c.utterance->pcm.size());
  c.utterance->pcm.insert(c.utterance->pcm.end(), wav, wav + std::max(count, 0));
  const auto chunk_end = static_cast<int64_t>(c.utterance->pcm.size());
  c.chunk_events.clear();
  for (espeak_EVENT* e = events; e != nullptr && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
    if (e->type != espeakEVENT_PHONEME) continue;
    // The name is up to 8 bytes, not terminated when all 8 are used.
    char name[9] = {};
    std::memcpy(name, e->id.string, 8);
    // `sample` counts from the start of this espeak_Synth call, which is the utterance; keep it
    // inside the audio and in order.
    int64_t at = std::clamp<int64_t>(e->sample, chunk_start, std::max(chunk_start, chunk_end - 1));
    if (!c.utterance->phonemes.empty()) at = std::max(at, c.utterance->phonemes.back().sample);
    c.utterance->phonemes.push_back({name, at});
    c.chunk_events.push_back({name, at});
  }
  if (c.sink != nullptr && *c.sink) {
    if (!(*c.sink)(std::span<const int16_t>(c.utterance->pcm.data() + chunk_start,
                                            static_cast<size_t>(chunk_end - chunk_start)),
                   c.chunk_events)) {
      c.stopped = true;
      return 1;
    }
  }
  return 0;
}

base::Status ensureReady() {
  if (g_ready) return base::Ok{};
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                     espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
  if (rate <= 0) {
    return base::plainError(
        "espeak-ng could not start: its data is missing (install the Debian "
        "package espeak-ng-data)");
  }
  if (rate != kSampleRate) {
    return base::plainError("espeak-ng writes " + std::to_string(rate) + " Hz, not the " +
                            std::to_string(kSampleRate) + " Hz toonface times its speech by");
  }
  espeak_SetSynthCallback(onSynth);
  g_ready = true;
  return base::Ok{};
}

// Selects `voice`, else its base language ("en-gb-x-rp" → "en"), else "en"; notes a fallback.
std::string selectVoice(const std::string& voice, std::string& notice) {
  if (voice == g_voice) return voice;
  if (espeak_SetVoiceByName(voice.c_str()) == EE_OK) {
    g_voice = voice;
    return voice;
  }
  const std::string base = voice.substr(0, voice.find('-'));
  for (const std::string& candidate : {base, std::string("en")}) {
    if (candidate.empty() || candidate == voice) continue;
    if (espeak_SetVoiceByName(candidate.c_str()) == EE_OK) {
      notice = "voice '" + voice + "' is not installed; speaking with '" + candidate +
               "' (toonface voices lists them)";
      g_voice = candidate;
      return candidate;
    }
  }
  notice = "voice '" + voice + "' is not installed and neither is 'en'";
  return "";
}

}  // namespace

base::Result<std::vector<Voice>> voices() {
  std::lock_guard lock(g_lock);
  if (base::Status s = ensureReady(); !s) return s.error();
  std::vector<Voice> out;
  for (const espeak_VOICE** v = espeak_ListVoices(nullptr); v != nullptr && *v != nullptr; ++v) {
    // languages: pairs of a priority byte and a NUL-terminated name; the first is the main one.
    const char* languages = (*v)->languages;
    out.push_back({(*v)->name != nullptr ? (*v)->name : "",
                   languages != nullptr && languages[0] != '\0' ? languages + 1 : "",
                   (*v)->identifier != nullptr ? (*v)->identifier : ""});
  }
  std::sort(out.begin(), out.end(),
            [](const Voice& a, const Voice& b) { return a.language < b.language; });
  return out;
}

base::Result<Utterance> synthesize(std::string_view text, const VoiceOptions& options,
                                   const ChunkSink& sink) {
  std::lock_guard lock(g_lock);
  if (base::Status s = ensureReady(); !s) return s.error();
  Utterance u;
  const std::string used = selectVoice(options.voice, u.notice);
  if (used.empty()) return base::plainError(u.notice);
  u.language = used;
  if (const espeak_VOICE* v = espeak_GetCurrentVoice();
      v != nullptr && v->languages != nullptr && v->languages[0] != '\0') {
    u.language = v->languages + 1;
  }
  espeak_SetParameter(espeakRATE, std::clamp(options.rate, 80, 450), 0);
  espeak_SetParameter(espeakPITCH, std::clamp(options.pitch, 0, 100), 0);
  espeak_SetParameter(espeakVOLUME, std::clamp(options.volume, 0, 200), 0);
  Collector c;
  c.utterance = &u;
  c.sink = &sink;
  g_collector = &c;
  const std::string buffer(text);
  const espeak_ERROR e = espeak_Synth(buffer.c_str(), buffer.size() + 1, 0, POS_CHARACTER, 0,
                                      espeakCHARS_UTF8, nullptr, nullptr);
  g_collector = nullptr;
  if (e != EE_OK && !c.stopped) return base::plainError("espeak-ng could not speak the text");
  return u;
}

}  // namespace toon::speech
