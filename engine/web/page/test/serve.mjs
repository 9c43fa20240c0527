// node serve.mjs URL SHOT.png: the chat page of `toonface serve` in headless Chromium (Debian's,
// driven by puppeteer-core), as a person uses it: it loads with no console error and asks
// nothing of any other host; the face is drawn; type a line, press Enter: the reply appears as
// text in the history and as a subtitle, Web Audio plays it, the mouth moves on the canvas while
// it speaks; a second line too. Measures, in the page, the time from Enter to the first mouth
// motion and to the first sound. Saves a screenshot mid-reply; prints the figures; exits 1 on the
// first failure.
// SPDX-License-Identifier: GPL-3.0-or-later
import puppeteer from 'puppeteer-core';

const [url, shotPath] = process.argv.slice(2);
const origin = new URL(url).origin;
const errors = [];
let browser = null;
const fail = async (why) => {
  console.error(`FAIL: ${why}`);
  if (errors.length) console.error(errors.join('\n'));
  if (browser) await browser.close();
  process.exit(1);
};
browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  // (root needs --no-sandbox; WebGL without a GPU goes through SwiftShader)
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--mute-audio',
         '--autoplay-policy=user-gesture-required'],
});
const page = await browser.newPage();
await page.setViewport({ width: 900, height: 560 });
page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
page.on('pageerror', (e) => errors.push(String(e)));
page.on('response', (r) => { if (r.status() >= 400) errors.push(`${r.status()} for ${r.url()}`); });
page.on('requestfailed', (r) => errors.push(`request failed: ${r.url().slice(0, 80)}`));
page.on('request', (r) => {
  if (!r.url().startsWith(origin) && !r.url().startsWith('data:') && !r.url().startsWith('blob:'))
    errors.push(`the page asked another host: ${r.url()}`);
});
const response = await page.goto(url, { waitUntil: 'load' });
const csp = response.headers()['content-security-policy'] || '';
if (!csp.includes("default-src 'none'")) await fail(`no restrictive CSP: ${csp}`);
await page.waitForFunction(() => window.toonface && (window.toonface.ready || window.toonface.error),
                           { timeout: 60000 });
if (await page.evaluate(() => window.toonface.error)) await fail(await page.evaluate(() => window.toonface.error));

// The face is drawn.
const full = await page.evaluate(() => window.toonface.pixels({ x: 0, y: 0, width: document.getElementById('face').clientWidth, height: document.getElementById('face').clientHeight }));
const colours = new Set();
for (let i = 0; i < full.length; i += 4 * 7) colours.add((full[i] >> 3) << 10 | (full[i + 1] >> 3) << 5 | full[i + 2] >> 3);
const rect = await page.evaluate(() => window.toonface.mouthRect());
console.log(`face drawn: ${colours.size} colours; the mouth at ${Math.round(rect.x)},${Math.round(rect.y)} ${Math.round(rect.width)}x${Math.round(rect.height)} px`);
if (colours.size < 20) await fail(`the canvas has only ${colours.size} colours: no face drawn`);
if (!(rect.width > 10 && rect.height > 3)) await fail('the mouth is not on screen');
const mouth = { x: rect.x - 4, y: rect.y - 4, width: rect.width + 8, height: rect.height + 16 };
const rest = await page.evaluate((r) => window.toonface.pixels(r), mouth);
const changed = (a, b) => { let n = 0; for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 30) ++n; return n; };

async function say(line, shot) {
  const before = await page.evaluate(() => window.toonface.replies);
  await page.click('#line');
  await page.keyboard.type(line);
  await page.keyboard.press('Enter');
  await page.waitForFunction((n) => window.toonface.replies > n, { timeout: 20000 }, before)
    .catch(() => {});
  const turn = await page.evaluate(() => window.toonface.turns.at(-1));
  if (!turn) await fail(`no reply to "${line}"`);
  const history = await page.$eval('#history', (e) => e.textContent);
  if (!history.includes(turn.text)) await fail(`the reply "${turn.text}" is not in the history`);
  const subtitle = await page.$eval('#subtitle', (e) => e.textContent);
  // While it speaks: the mouth's pixels against the face at rest, and the sound's clock.
  let most = 0, probes = 0, shotTaken = false, audioMax = -1;
  while (await page.evaluate(() => window.toonface.speaking) && probes < 400) {
    const now = await page.evaluate((r) => window.toonface.pixels(r), mouth);
    most = Math.max(most, changed(rest, now));
    audioMax = Math.max(audioMax, await page.evaluate(() => window.toonface.audioTime()));
    ++probes;
    if (shot && !shotTaken && audioMax > 0.6) {
      await page.screenshot({ path: shot });
      shotTaken = true;
    }
    await new Promise((r) => setTimeout(r, 40));
  }
  const f = await page.evaluate(() => ({ mouth: window.toonface.mouthMs.at(-1), fap: window.toonface.firstFapMs.at(-1), sound: window.toonface.soundMs.at(-1), state: window.toonface.audioState(), end: window.toonface.turns.at(-1).end }));
  console.log(`"${line}" → "${turn.text}" (${turn.mood || 'no mood'}): subtitle shown: ${subtitle === turn.text}; ` +
              `Enter → first FAP frame ${f.fap?.toFixed(1)} ms, first sample heard ${f.sound?.toFixed(1)} ms, first mouth motion drawn ${f.mouth?.toFixed(1)} ms; the sound's clock reached ${audioMax.toFixed(2)} s ` +
              `of ${f.end?.seconds} s (${f.state}); up to ${most} mouth pixels changed (${probes} probes)`);
  if (subtitle !== turn.text) await fail('no subtitle while it speaks');
  if (!(f.mouth > 0)) await fail('the mouth never moved');
  if (f.state !== 'running' || !(audioMax > 0.3)) await fail('Web Audio did not play');
  if (most < 10) await fail('the canvas did not change at the mouth while it spoke');
  if (shot && !shotTaken) await fail('no screenshot mid-reply');
  return f.mouth;
}
const a = await say('hello', shotPath);
const b = await say('what is a viseme?');
if (errors.length) await fail(`console errors:\n${errors.join('\n')}`);
console.log(`Enter → first mouth motion in the page: ${a.toFixed(1)} ms, ${b.toFixed(1)} ms`);
await browser.close();
