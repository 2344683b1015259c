/**
 * Two-handed styling in the real app, in real Chromium, through the real
 * server's relay: a scripted tracker turns the head and combs, and the result
 * equals the same stroke made with the mouse; unpaired and malformed clients
 * change nothing; a paired device is listed and its Drop button disconnects
 * it; the phone page turns the head; the desktop rotor's keys turn
 * it; and in WebXR (IWER's emulated headset) the left grip turns the head and
 * the right trigger applies the tool.
 */
import { mkdirSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { Quaternion, Vector3 } from 'three';
import { WebSocket } from 'ws';
import { startApp, type AppHarness } from './app-harness.ts';
import { drag, headPose, LIGHT_DENSITY, settle, state, stats, type Stats } from './page-steps.ts';
import { orientationLooking } from '../../src/input/pose.ts';
import type { ToolSample } from '../../src/tools/tool-sample.ts';

const OUT = 'test-output';
const shot = (page: Page, name: string) => page.screenshot({ path: `${OUT}/two-hands-${name}.png` });
const coif = (page: Page) => ({
  code: () => page.evaluate(() => window.coif.pairing().code),
  lastOperation: () => page.evaluate(() => JSON.parse(window.coif.document()!).operations.at(-1)),
});
const wait = (ms: number) => new Promise((r) => setTimeout(r, ms));

/** A tracker: a WebSocket client of the relay, with what it was told. */
async function tracker(url: string) {
  const ws = new WebSocket(url.replace(/^http/, 'ws') + 'relay');
  const got: { type: string; reason?: string }[] = [];
  ws.on('message', (d) => got.push(JSON.parse(d.toString())));
  const closed = new Promise<number>((r) => ws.on('close', (c) => r(c)));
  await new Promise((r, j) => { ws.once('open', r); ws.once('error', j); });
  return {
    ws, got, closed,
    send: (m: unknown) => ws.send(typeof m === 'string' ? m : JSON.stringify(m)),
    head: (q: Quaternion) => ws.send(JSON.stringify({ type: 'pose', role: 'head', sensor: 'rotor', t: performance.timeOrigin + performance.now(), q: q.toArray() })),
  };
}
const yaw = (deg: number) => new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), (deg * Math.PI) / 180);

function maxTipDifference(a: Stats, b: Stats): number {
  let d = 0;
  for (let i = 0; i < a.tips.length; i++) d = Math.max(d, Math.abs(a.tips[i] - b.tips[i]));
  return d;
}

describe('two-handed styling', () => {
  let app: AppHarness;
  let page: Page;
  let grown: Stats;
  beforeAll(async () => {
    mkdirSync(OUT, { recursive: true });
    app = await startApp();
    page = await app.open(`?xr=emulate&density=${LIGHT_DENSITY}`);
    await settle(page);
    grown = await stats(page);
    await page.waitForFunction(() => !!window.coif.pairing().code, undefined, { timeout: 10_000 });
  }, 240_000);
  afterAll(async () => { await app?.close(); });

  it('refuses a client that has not paired, and one with a wrong code: the head does not move', async () => {
    const code = (await coif(page).code())!;
    const stranger = await tracker(app.url);
    stranger.head(yaw(90));
    expect(await stranger.closed).toBe(4001);
    const guesser = await tracker(app.url);
    guesser.send({ type: 'hello', code: code === '999999' ? '999998' : '999999' });
    guesser.head(yaw(90));
    expect(await guesser.closed).toBe(4001);
    expect(guesser.got.map((m) => m.reason)).toContain('wrong pairing code');
    await wait(200);
    expect((await headPose(page)).yaw).toBe(0);
    expect(app.relayLog.some((l) => l.includes('pair first'))).toBe(true);
  });

  let rig: Awaited<ReturnType<typeof tracker>>;
  it('pairs a tracker with the code the app shows, and its head sensor turns the head', async () => {
    const code = await page.locator('#pair-code').textContent();
    expect(code).toBe(await coif(page).code());
    rig = await tracker(app.url);
    rig.send({ type: 'hello', code, name: 'Scripted tracker' });
    await page.waitForFunction(() => document.querySelector('#devices')?.textContent?.includes('Scripted tracker'), undefined, { timeout: 5000 });
    // The first pose keeps the head where it is; then it turns with the sensor.
    rig.head(new Quaternion());
    rig.head(yaw(40));
    await page.waitForFunction(() => Math.abs(window.coif.headPose().yaw - 40) < 0.01, undefined, { timeout: 5000 });
    expect(await page.locator('#head-pose').textContent()).toContain('Turned 40°');
  });

  it('shrugs off malformed messages: they are refused and logged, the head and the hair stay, the app goes on', async () => {
    const before = await stats(page);
    for (const bad of ['{"type":"pose"', '{"type":"pose","role":"head","t":1,"q":[0,0,0,0]}', '{"type":"pose","role":"head","t":1,"q":[1,0,0]}', '{"type":"pose","role":"tool","t":1,"q":[0,0,0,1],"p":[0,0,1e9]}', '[]', '{"type":"launch"}']) rig.send(bad);
    await wait(300);
    expect(rig.got.filter((m) => m.type === 'rejected').length).toBe(6);
    expect((await headPose(page)).yaw).toBeCloseTo(40, 2);
    expect(maxTipDifference(before, await stats(page))).toBe(0);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
    expect(rig.ws.readyState).toBe(WebSocket.OPEN);
    const logged = app.relayLog.filter((l) => l.includes('(Scripted tracker): '));
    for (const reason of ['not JSON', 'q: must not be zero', 'q: must be an array of 4 numbers', 'p[2]: must be within', 'message: must be an object', 'type: must be']) {
      expect(logged.some((l) => l.includes(reason)), reason).toBe(true);
    }
  });

  it('combs with the tracked tool exactly as with the mouse, on the turned head', async () => {
    expect((await state(page)).tool).toBe('comb');
    // The mouse: a comb stroke across the turned head's hair.
    await drag(page, [-2, 16, 9], [10, 8, 2], 10);
    await shot(page, '1-mouse-comb');
    const mouseOp = await coif(page).lastOperation() as { tool: string; path: number[][] };
    const byMouse = await stats(page);
    expect(mouseOp.tool).toBe('comb');
    expect(mouseOp.path.length).toBeGreaterThan(5);
    expect(maxTipDifference(grown, byMouse)).toBeGreaterThan(1);
    await page.keyboard.press('Control+z');
    await settle(page);
    expect(maxTipDifference(grown, await stats(page))).toBe(0);

    // The tracker: the tool sensor goes through the same head-frame samples, held relative to the turned physical head.
    const head = yaw(40);
    // A saved path sample is its position and direction, six numbers.
    const samples = mouseOp.path.map((n): ToolSample => ({ position: [n[0], n[1], n[2]], direction: [n[3], n[4], n[5]] }));
    for (let i = 0; i <= samples.length; i++) {
      const s = samples[Math.min(i, samples.length - 1)];
      const inHead = orientationLooking(new Vector3(...s.direction), new Vector3(1, 0, 0));
      const q = head.clone().multiply(inHead);
      const p = new Vector3(...s.position).multiplyScalar(0.01).applyQuaternion(head);
      rig.send({ type: 'pose', role: 'tool', sensor: 'stylus', t: Date.now(), q: q.toArray(), p: p.toArray(), buttons: { apply: i < samples.length } });
      await wait(30);
    }
    await settle(page);
    await shot(page, '2-tracker-comb');
    const trackerOp = await coif(page).lastOperation() as { tool: string; path: number[][] };
    expect((await state(page)).history.done).toEqual(['Comb']);
    expect(trackerOp.path.length).toBe(samples.length);
    trackerOp.path.forEach((s, i) => {
      for (let k = 0; k < 3; k++) {
        expect(s[k]).toBeCloseTo(samples[i].position[k], 4);
        expect(s[3 + k]).toBeCloseTo(samples[i].direction[k], 5);
      }
    });
    expect(maxTipDifference(byMouse, await stats(page))).toBeLessThan(1e-3);
  });

  it('keeps the head where it was when the tracker disconnects', async () => {
    rig.ws.close();
    await page.waitForFunction(() => document.querySelector('#devices')?.textContent === 'No device paired', undefined, { timeout: 5000 });
    expect((await headPose(page)).yaw).toBeCloseTo(40, 2);
    await page.locator('#calibrate').click();
    expect((await headPose(page)).yaw).toBe(0);
  });

  it('lists a paired device with a Drop button that disconnects it for good', async () => {
    const code = (await coif(page).code())!;
    const spare = await tracker(app.url);
    spare.send({ type: 'hello', code, name: 'Spare tracker' });
    const row = page.locator('#devices [data-device]', { hasText: 'Spare tracker' });
    await row.waitFor({ timeout: 5000 });
    // The code is spent: the dialog shows the next one.
    await page.waitForFunction((c) => { const shown = document.querySelector('#pair-code')?.textContent; return shown !== c && /^\d{6}$/.test(shown ?? ''); }, code, { timeout: 5000 });
    await row.locator('.drop-device').click();
    expect(await spare.closed).toBe(4003);
    await page.waitForFunction(() => document.querySelector('#devices')?.textContent === 'No device paired', undefined, { timeout: 5000 });
    // Dropped, its spent code does not bring it back.
    const again = await tracker(app.url);
    again.send({ type: 'hello', code, name: 'Spare tracker' });
    expect(await again.closed).toBe(4001);
    expect(again.got.map((m) => m.reason)).toContain('wrong pairing code');
    expect(await page.locator('#devices').textContent()).toBe('No device paired');
  });

  it('turns the head with the desktop rotor keys while the mouse is free', async () => {
    await page.locator('#calibrate').click();
    await page.mouse.move(450, 350);
    await page.keyboard.down('KeyE');
    await wait(500);
    await page.keyboard.up('KeyE');
    const turned = (await headPose(page)).yaw;
    // 90° a second.
    expect(turned).toBeGreaterThan(20);
    expect(turned).toBeLessThan(70);
    await page.keyboard.down('KeyQ');
    await wait(250);
    await page.keyboard.up('KeyQ');
    expect((await headPose(page)).yaw).toBeLessThan(turned - 10);
  });

  it('turns the head with the phone page: a phone turned on a turntable turns the head about the vertical', async () => {
    await page.locator('#calibrate').click();
    const phone = await app.browser.newPage();
    const code = (await coif(page).code())!;
    await phone.goto(`${app.url}phone.html#code=${code}`);
    expect(await phone.locator('#code').inputValue()).toBe(code);
    await phone.locator('#start').click();
    await phone.waitForFunction(() => document.querySelector('#state')?.textContent?.startsWith('Paired'), undefined, { timeout: 30_000 });
    const orient = (alpha: number) => phone.evaluate((a) => window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', { alpha: a, beta: 0, gamma: 0 })), alpha);
    await orient(10);
    await wait(50);
    await orient(40);
    await page.waitForFunction(() => Math.abs(window.coif.headPose().yaw - 30) < 0.01, undefined, { timeout: 30_000 });
    expect(Math.abs((await headPose(page)).pitch)).toBeLessThan(0.01);
    await phone.close();
    await page.waitForFunction(() => document.querySelector('#devices')?.textContent === 'No device paired', undefined, { timeout: 30_000 });
  });

  it('styles in WebXR: the left grip turns the head, the right trigger combs', async () => {
    await page.locator('#calibrate').click();
    await page.locator('#enter-vr').click();
    await page.waitForFunction(() => window.coif.xrActive(), undefined, { timeout: 10_000 });
    // Each frame of the session reads the controllers: every change is waited on for frames, not for a time, which the load stretches.
    const xrFrames = async (n = 2) => {
      const at = await page.evaluate(() => window.coif.state().frames);
      await page.waitForFunction((f) => window.coif.state().frames >= f, at + n, { timeout: 60_000, polling: 20 });
    };
    type Device = { controllers: Record<'left' | 'right', { position: { set(x: number, y: number, z: number): void }; quaternion: { set(x: number, y: number, z: number, w: number): void }; updateButtonValue(id: string, v: number): void }> };
    const xr = <T>(fn: (d: Device, arg: T) => void, arg: T) => page.evaluate(([f, a]) => new Function('d', 'a', `(${f})(d, a)`)((window as unknown as { xrDevice: Device }).xrDevice, a), [fn.toString(), arg] as const);
    // Grip with the left hand and turn it 30° about the vertical.
    await xr((d) => { d.controllers.left.quaternion.set(0, 0, 0, 1); d.controllers.left.updateButtonValue('squeeze', 1); }, 0);
    await xrFrames();
    const s = Math.sin(Math.PI / 12), c = Math.cos(Math.PI / 12);
    await xr((d, q) => d.controllers.left.quaternion.set(q[0], q[1], q[2], q[3]), [0, s, 0, c]);
    await xrFrames();
    await xr((d) => d.controllers.left.updateButtonValue('squeeze', 0), 0);
    await xrFrames();
    expect((await headPose(page)).yaw).toBeCloseTo(30, 0);
    const before = await stats(page), done = (await state(page)).history.done;
    // The right controller sweeps through the hair in front of the head with the trigger held.
    const start = await page.evaluate(() => {
      const n = window.coif.nearestNode(0, 14, 12);
      return n;
    });
    // The head sits at (0, 1.35, -0.45) m, life size, turned 30°.
    const world = (p: number[]) => new Vector3(...p).multiplyScalar(0.01).applyQuaternion(yaw(30)).add(new Vector3(0, 1.35, -0.45)).toArray();
    const path = [0, 1, 2, 3, 4, 5, 6].map((k) => world([start[0] + k * 1.5, start[1] - k, start[2]]));
    // The tip is 4 cm ahead of the hand, which points at the head (-z).
    const hand = (p: number[]) => [p[0], p[1], p[2] + 0.04];
    await xr((d, p) => { d.controllers.right.position.set(p[0], p[1], p[2]); d.controllers.right.quaternion.set(0, 0, 0, 1); }, hand(path[0]));
    await xrFrames();
    await xr((d) => d.controllers.right.updateButtonValue('trigger', 1), 0);
    for (const p of path) { await xr((d, q) => d.controllers.right.position.set(q[0], q[1], q[2]), hand(p)); await xrFrames(); }
    await xr((d) => d.controllers.right.updateButtonValue('trigger', 0), 0);
    await xrFrames();
    await shot(page, '3-webxr');
    await page.waitForFunction(() => !window.coif.state().busy, undefined, { timeout: 60_000 });
    expect((await state(page)).history.done).toEqual([...done, 'Comb']);
    expect(maxTipDifference(before, await stats(page))).toBeGreaterThan(0.5);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
  });
});
