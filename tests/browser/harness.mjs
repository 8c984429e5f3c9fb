// What the browser tests share (report.test.mjs, compare.test.mjs): their
// command line, the checks before any browser starts (Debian's chromium,
// playwright-core, the triflock binary), the launch of headless chromium with
// a fresh profile, and the tally of named checks that sets the exit status
// (0 all passed, 1 a check failed, 77 skipped: no chromium).
import { existsSync, mkdtempSync } from 'node:fs';
import { join } from 'node:path';

// --name value pairs (a flag without a value is true)
export function parseArgs(argv = process.argv.slice(2)) {
  return Object.fromEntries(
    argv.reduce((pairs, arg, i, all) => {
      if (arg.startsWith('--')) pairs.push([arg.slice(2), all[i + 1]?.startsWith('--') ? true : all[i + 1] ?? true]);
      return pairs;
    }, []),
  );
}

export const chromiumPath = process.env.TRIFLOCK_CHROMIUM ?? '/usr/bin/chromium';

// playwright-core's chromium, once chromium, playwright-core (installed in `here`) and the
// triflock binary are there; exits 77 (skip) or 1 otherwise
export async function prepare(here, triflock) {
  if (!existsSync(chromiumPath)) {
    console.log(`SKIP: ${chromiumPath} not found; install Debian's chromium (apt-get install chromium)`);
    process.exit(77);
  }
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch {
    console.error(`playwright-core is not installed: run npm ci in ${here}`);
    process.exit(1);
  }
  if (!triflock || !existsSync(triflock)) {
    console.error(`the triflock binary is missing (--triflock ${triflock}): build it first`);
    process.exit(1);
  }
  return chromium;
}

// headless chromium with a fresh profile under `work`, never a downloaded browser
export function launch(chromium, work) {
  return chromium.launchPersistentContext(mkdtempSync(join(work, 'profile-')), {
    executablePath: chromiumPath,
    headless: true,
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
    ],
    viewport: { width: 1400, height: 1000 },
  });
}

const results = [];

// runs one named check, printing ok / not ok with the first lines of its error
export async function check(name, fn) {
  try {
    await fn();
    results.push([name, null]);
    console.log(`ok - ${name}`);
  } catch (error) {
    results.push([name, error]);
    console.log(`not ok - ${name}\n  ${String(error?.stack ?? error).split('\n').slice(0, 6).join('\n  ')}`);
  }
}

// prints the tally and exits 1 when any check failed
export function finish() {
  const failed = results.filter(([, error]) => error).length;
  console.log(`${results.length - failed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}
