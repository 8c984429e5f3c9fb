// Screenshot of a run's report.html for the docs:
//   node tools/screenshot-report.mjs RUN_DIR OUT.png [TIME_FRACTION]
// Uses Debian's chromium through the browser test's playwright-core.
import { createRequire } from 'node:module';
import { mkdtempSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { tmpdir } from 'node:os';

const require = createRequire(new URL('../tests/browser/package.json', import.meta.url));
const { chromium } = require('playwright-core');
const [runDir, out, fraction = '0.45'] = process.argv.slice(2);
const context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'triflock-shot-')), {
  executablePath: '/usr/bin/chromium',
  headless: true,
  viewport: { width: 1400, height: 900 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
});
const page = await context.newPage();
await page.goto('file://' + resolve(runDir, 'report.html'));
await page.waitForFunction(() => window.__triflock && window.__triflock.renderedFrames() > 1);
const frames = await page.evaluate(() => window.__triflock.frameCount);
const slider = page.locator('input[type=range]').first();
await slider.evaluate((el, v) => { el.value = String(v); el.dispatchEvent(new Event('input', { bubbles: true })); },
                      Math.round(frames * Number(fraction)));
await page.waitForTimeout(800);
await page.screenshot({ path: out });
await context.close();
