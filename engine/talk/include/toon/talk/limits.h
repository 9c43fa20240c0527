// The defaults and caps of a turn, in one place: the chat, say and serve read them from here.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>

namespace toon::talk {

// The mood intensity say, play, chat and serve use unless told: the emotion sets a fifth beyond
// what they are made at, a cartoon's overstatement (docs/expressions.md).
constexpr float kDefaultMoodIntensity = 1.2f;

// A reply longer than this is cut at a character boundary (chat and serve; a bot's or a model's
// text is untrusted).
constexpr size_t kReplyBytes = 1000;

// A reply's speech stops here (seconds): a reply within kReplyBytes can still be long to hear.
constexpr double kSpeechSeconds = 30.0;

// What `say` takes from its own user: a text of up to 1 MiB, spoken for up to an hour.
constexpr size_t kSayTextBytes = 1u << 20;
constexpr double kSaySpeechSeconds = 3600.0;

// A typed line (the chat's window or stdin, the bot's stdin) is cut here before the bot sees it.
constexpr size_t kLineBytes = 1000;

}  // namespace toon::talk
