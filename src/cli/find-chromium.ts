/**
 * Where the Chromium that `coif render`, the browser tests and the benchmarks
 * drive is: CHROMIUM_PATH when set (used as given, so a wrong one is named
 * in the error), else the first of the usual places a package manager or
 * installer puts Chromium or Chrome.
 */
import { existsSync } from 'node:fs';

export const CHROMIUM_PLACES = [
  '/usr/bin/chromium', '/usr/bin/chromium-browser', '/usr/bin/google-chrome', '/usr/bin/google-chrome-stable',
  '/opt/google/chrome/chrome', '/snap/bin/chromium', '/usr/local/bin/chromium',
  '/Applications/Chromium.app/Contents/MacOS/Chromium', '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
];

export function findChromium(env: NodeJS.ProcessEnv = process.env, places = CHROMIUM_PLACES): string | undefined {
  if (env.CHROMIUM_PATH) return env.CHROMIUM_PATH;
  return places.find((p) => existsSync(p));
}

/** The one line that says why there is no Chromium to drive and what to do about it. */
export function missingChromium(env: NodeJS.ProcessEnv = process.env): string {
  return env.CHROMIUM_PATH
    ? `no Chromium at ${env.CHROMIUM_PATH}: install the Debian package "chromium" or set CHROMIUM_PATH`
    : `no Chromium found (CHROMIUM_PATH, ${CHROMIUM_PLACES[0]} or the usual places): install the Debian package "chromium" (apt-get install chromium) or set CHROMIUM_PATH`;
}

/** The Chromium to drive, or an error (from `error`) saying what to install. */
export function requireChromium(env: NodeJS.ProcessEnv = process.env, places = CHROMIUM_PLACES, error = (message: string) => new Error(message)): string {
  const found = findChromium(env, places);
  if (!found || !existsSync(found)) throw error(missingChromium(env));
  return found;
}
