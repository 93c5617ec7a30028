// End-to-end test of the rating page: Debian's chromium driven by playwright-core (no browser
// download) completes a 6-clip study as two participants against `iamatree study serve`, one of
// them reloading half-way (resume), and the stored answers are checked line by line.
// Usage: node e2e.mjs BASE_URL STUDY_DIR
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import assert from 'node:assert/strict';

const [base, dir] = process.argv.slice(2);
const manifest = JSON.parse(fs.readFileSync(path.join(dir, 'manifest.json'), 'utf8'));
const orders = JSON.parse(fs.readFileSync(path.join(dir, 'orders.json'), 'utf8')).orders;
const adjectives = manifest.ratings.adjectives;

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--headless', '--disable-gpu', '--disable-background-networking',
         '--disable-component-update', '--no-first-run', '--disable-sync', '--mute-audio',
         '--autoplay-policy=no-user-gesture-required'],
});
const expected = new Map();  // "participant/stimulus" -> answer
const outside = [];

async function openPage(participant) {
  const page = await browser.newPage();
  page.on('request', (r) => { if (!r.url().startsWith(base)) outside.push(r.url()); });
  page.on('pageerror', (e) => { throw e; });
  await page.goto(`${base}/index.html?participant=${participant}`);
  await page.waitForSelector('body[data-ready]');
  assert.equal(await page.inputValue('#participant'), participant);
  assert.ok(await page.isDisabled('#start'), 'start before consent');
  await page.check('#agree');
  await page.click('#start');
  return page;
}

// Waits for the trial titled `heading` (startTrial sets it, resets and locks the form in one
// task), then for its clip to end, checking that nothing can be answered before.
async function watch(page, heading) {
  await page.waitForFunction((h) => {
    const el = document.getElementById('trial-heading');
    return !document.getElementById('trial').hidden && el.textContent.startsWith(h);
  }, heading);
  assert.ok(await page.isDisabled('#next'), 'next before the clip ended');
  assert.ok(await page.isDisabled('#valence-4'), 'ratings before the clip ended');
  await page.waitForSelector('#valence-group:not([disabled])', { timeout: 20000 });
}

async function answerTrial(page, participant, k, useKeyboard) {
  await watch(page, `Clip ${k + 1} of 6`);
  const heading = await page.textContent('#trial-heading');
  const src = await page.evaluate(() => document.getElementById('video').currentSrc);
  const stimulus = src.match(/clips\/(s\d+)\.mp4$/)[1];
  assert.equal(heading, `Clip ${k + 1} of 6`);
  assert.equal(stimulus, orders[participant][k], 'the page follows the participant order');
  const valence = 1 + (k % 7), arousal = 7 - (k % 7), adjective = adjectives[(k * 2) % 9];
  if (useKeyboard) {
    // Radio groups are native: Tab reaches the group, Space selects, arrows move and select.
    await page.focus('#play');
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'valence-1');
    await page.keyboard.press('Space');
    for (let i = 1; i < valence; i++) await page.keyboard.press('ArrowRight');
    assert.equal(await page.evaluate(() => document.querySelector('input[name="valence"]:checked').value),
                 String(valence));
  } else {
    await page.check(`#valence-${valence}`);
  }
  assert.ok(await page.isDisabled('#next'), 'next before every item is answered');
  await page.check(`#arousal-${arousal}`);
  await page.check(`input[name="adjective"][value="${adjective}"]`);
  assert.ok(!(await page.isDisabled('#next')));
  const posted = page.waitForResponse((r) => r.url().endsWith('/api/answer'));
  if (useKeyboard) {
    await page.focus(`input[name="adjective"][value="${adjective}"]`);
    await page.keyboard.press('Enter');  // implicit form submission
  } else {
    await page.click('#next');
  }
  assert.equal((await posted).status(), 200);
  expected.set(`${participant}/${stimulus}`, { trial: k, valence, arousal, adjective });
}

async function practice(page) {
  await watch(page, 'Practice');
  await page.check('#valence-4');
  await page.check('#arousal-4');
  await page.check('input[name="adjective"][value="Neutral"]');
  await page.click('#next');  // not stored
}

// P01: practice, then all six clips (the first answered with the keyboard only).
let page = await openPage('P01');
await practice(page);
for (let k = 0; k < 6; k++) await answerTrial(page, 'P01', k, k === 0);
await page.waitForSelector('#done:not([hidden])');
await page.close();

// P02: practice and three clips, then the page is reloaded: no practice again, clip 4 next.
page = await openPage('P02');
await practice(page);
for (let k = 0; k < 3; k++) await answerTrial(page, 'P02', k, false);
await page.close();
page = await openPage('P02');
for (let k = 3; k < 6; k++) await answerTrial(page, 'P02', k, false);
await page.waitForSelector('#done:not([hidden])');
await page.close();
await browser.close();

assert.deepEqual(outside, [], 'nothing fetched from outside the study server');
const lines = fs.readFileSync(path.join(dir, 'answers.jsonl'), 'utf8').split('\n');
assert.equal(lines.pop(), '', 'the log ends with a newline');
assert.equal(lines.length, 12, 'one line per answer, the practice not stored');
for (const line of lines) {
  const a = JSON.parse(line);
  const want = expected.get(`${a.participant}/${a.stimulus}`);
  assert.ok(want, `unexpected answer ${line}`);
  assert.equal(a.trial, want.trial);
  assert.equal(a.valence, want.valence);
  assert.equal(a.arousal, want.arousal);
  assert.equal(a.adjective, want.adjective);
  assert.ok(a.rt_ms >= 0);
  expected.delete(`${a.participant}/${a.stimulus}`);
}
assert.equal(expected.size, 0);
console.log('study browser test: 2 participants x 6 clips answered and stored');
