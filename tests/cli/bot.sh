#!/usr/bin/env bash
# toonface bot as a user runs it: one reply line per input line; --check reports; the bundled bot
# is what tools/botgen.py writes.
# usage: bot.sh TOONFACE CHECKOUT
set -euo pipefail
toonface=$1
checkout=$(realpath "$2")
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

printf 'hello\nmy name is Kim\nwhat is my name\n\n\xff\xfe junk\n' | "$toonface" bot --seed 1 >"$work/out" 2>"$work/err"
[ "$(wc -l <"$work/out")" -eq 5 ] || fail "one reply line per input line"
sed -n 3p "$work/out" | grep >/dev/null 'Kim' || fail "remembers the name"
grep -q '^\[mood: joy' "$work/err" || fail "moods on stderr"
"$toonface" bot --check | grep >/dev/null 'categories' || fail "--check reports"
mkdir -p "$work/bad/aiml"
printf '<aiml><category><pattern>HI</pattern><template>hi</template></category></aiml>' >"$work/bad/aiml/good.aiml"
printf '<aiml>\n<category><pattern>X\n</aiml>' >"$work/bad/aiml/broken.aiml"
set +e
"$toonface" bot --check "$work/bad" >"$work/check"; rc=$?
set -e
[ $rc -eq 1 ] || fail "--check exits 1 on errors"
grep -q 'broken.aiml:3: not well-formed' "$work/check" || fail "file:line of the error: $(cat "$work/check")"
grep -q '1 categories' "$work/check" || fail "the rest still loads"
# What loading alone cannot see: an <srai> to itself, a cycle, a bare echo, a pattern input never
# meets after normalisation; warnings (exit 0), each at file:line.
mkdir -p "$work/lint/aiml" "$work/lint/substitutions"
printf '[[" whats "," what is "]]' >"$work/lint/substitutions/normal.substitution"
cat >"$work/lint/aiml/lint.aiml" <<'AIML'
<aiml>
<category><pattern>TELL ME *</pattern><template><srai>TELL ME <star/></srai></template></category>
<category><pattern>PING *</pattern><template><srai>PONG <star/></srai></template></category>
<category><pattern>PONG *</pattern><template><srai>PING <star/></srai></template></category>
<category><pattern>I AM *</pattern><template>You are <star/>?</template></category>
<category><pattern>WHATS UP</pattern><template>Not much.</template></category>
<category><pattern>I LIKE *</pattern><template>You like <person><star/></person>.</template></category>
</aiml>
AIML
"$toonface" bot --check "$work/lint" >"$work/lint.out" || fail "--check exits 1 on warnings alone"
grep >/dev/null 'lint.aiml:2: the category <srai>s to itself' "$work/lint.out" || fail "srai to itself: $(cat "$work/lint.out")"
grep >/dev/null 'an <srai> cycle: PING \* (.*lint.aiml:3) -> PONG \*' "$work/lint.out" || fail "srai cycle: $(cat "$work/lint.out")"
grep >/dev/null "lint.aiml:5: the template says the user's words (<star/>) without <person>" "$work/lint.out" || fail "bare echo: $(cat "$work/lint.out")"
grep >/dev/null 'lint.aiml:6: the pattern.s "WHATS UP" can never match' "$work/lint.out" || fail "unreachable pattern: $(cat "$work/lint.out")"
grep >/dev/null ' 4 warnings$' "$work/lint.out" || fail "the clean category is not flagged: $(cat "$work/lint.out")"
# A bot's reply cannot drive the terminal: escape sequences and other controls print as spaces.
mkdir -p "$work/esc/aiml"
printf '<aiml><category><pattern>*</pattern><template>red&#x1b;[31m title&#x1b;]0;pwned&#x7;&#xc2;&#x9b; end</template></category></aiml>' >"$work/esc/aiml/esc.aiml"
echo hi | "$toonface" bot --bot "$work/esc" >"$work/esc.out" 2>/dev/null
! grep -q $'\x1b\|\x07' "$work/esc.out" || fail "control characters reach the terminal: $(od -c "$work/esc.out" | head -3)"
grep -q 'red \[31m title' "$work/esc.out" || fail "the rest of the reply prints: $(cat "$work/esc.out")"
# The bundled bot is tools/botgen.py's output, file for file, and checks clean.
python3 "$checkout/tools/botgen.py" "$work/gen" >/dev/null
diff -r "$checkout/engine/dialog/bots/toon" "$work/gen" >"$work/gen.diff" || fail "engine/dialog/bots/toon is not what tools/botgen.py writes: $(head -5 "$work/gen.diff")"
"$toonface" bot --check "$work/gen" >"$work/gen.check"
grep >/dev/null ' 0 duplicate paths, 0 errors, 0 warnings$' "$work/gen.check" || fail "the bundled bot has problems: $(cat "$work/gen.check")"
echo "cli bot: all passed"
