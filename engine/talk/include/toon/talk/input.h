// What a user types, made safe for the bot and the voice, and a reply made safe for a terminal.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <string_view>

#include "toon/talk/limits.h"

namespace toon::talk {

// Makes a typed line safe for the bot and the voice: invalid UTF-8 and control characters become
// spaces, runs of spaces one, and at most `max_bytes` are kept (at a character boundary). `notice`
// says what was changed, or stays empty.
std::string sanitizeInput(std::string_view line, std::string& notice,
                          size_t max_bytes = kLineBytes);

// A reply made safe to print on a terminal: control characters (C0, DEL and C1, escape sequences
// among them) become spaces, so a bot cannot move the cursor, recolour or retitle the screen.
std::string printable(std::string_view text);

}  // namespace toon::talk
