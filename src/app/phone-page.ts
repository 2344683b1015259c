/**
 * The phone as the rotor (phone.html, opened from the app's QR code): its
 * orientation streams to the app through the server's relay as the "head"
 * sensor of the tracker protocol. The code comes in the address (#code=…) or
 * is typed. Browsers give a page the orientation only over HTTPS, and iOS only
 * after a tap: hence the Start button.
 */
import { CLOSE, CODE_DIGITS, MAX_RATE } from '../input/tracker-protocol.ts';
import { orientationOf } from '../input/device-orientation.ts';

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const codeInput = $<HTMLInputElement>('code'), start = $<HTMLButtonElement>('start'), state = $('state'), angles = $('angles');
codeInput.value = new URLSearchParams(location.hash.slice(1)).get('code') ?? '';

function say(text: string, error = false): void {
  state.textContent = text;
  state.classList.toggle('error', error);
}

let socket: WebSocket | null = null;
let paired = false;
let lastSent = 0;

function connect(code: string): void {
  socket?.close();
  paired = false;
  const ws = new WebSocket(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/relay`);
  socket = ws;
  say('Connecting…');
  ws.onopen = () => ws.send(JSON.stringify({ type: 'hello', code, name: 'Phone' }));
  ws.onmessage = (e) => {
    let msg: { type?: string; reason?: string };
    try { msg = JSON.parse(String(e.data)); } catch { return; }
    if (msg.type === 'welcome') { paired = true; say('Paired. Turn the phone to turn the head.'); }
    if (msg.type === 'rejected') say(`Refused: ${msg.reason ?? 'no reason given'}`, true);
  };
  ws.onclose = (e) => {
    paired = false;
    start.disabled = false;
    if (socket === ws) say(e.code === CLOSE.pairing ? 'Not paired: check the code shown in Coif.' : e.code === CLOSE.dropped ? 'Dropped in Coif. Enter the new code it shows to pair again.' : 'Disconnected from Coif. Press Start to connect again.', e.code !== 1000);
  };
}

window.addEventListener('deviceorientation', (e) => {
  if (!paired || !socket || e.alpha === null || e.beta === null || e.gamma === null) return;
  const now = performance.timeOrigin + performance.now();
  // Well under the relay's limit: orientation events may come faster than it allows.
  if (now - lastSent < 1000 / (MAX_RATE / 2)) return;
  lastSent = now;
  const q = orientationOf(e.alpha, e.beta, e.gamma, screen.orientation?.angle ?? 0);
  socket.send(JSON.stringify({ type: 'pose', role: 'head', sensor: 'phone', t: now, q: [q.x, q.y, q.z, q.w] }));
  angles.textContent = `α ${e.alpha.toFixed(0)}°  β ${e.beta.toFixed(0)}°  γ ${e.gamma.toFixed(0)}°`;
});

start.addEventListener('click', async () => {
  const code = codeInput.value.trim();
  if (!new RegExp(`^\\d{${CODE_DIGITS}}$`).test(code)) { say(`The code is ${CODE_DIGITS} digits, as Coif shows it.`, true); return; }
  if (!window.isSecureContext) { say('This page must be opened over https:// for the phone to share its orientation.', true); return; }
  // iOS asks the user, and only from a tap.
  const request = (DeviceOrientationEvent as unknown as { requestPermission?: () => Promise<string> }).requestPermission;
  if (request && (await request().catch(() => 'denied')) !== 'granted') { say('The orientation was not allowed: allow Motion & Orientation access and press Start again.', true); return; }
  start.disabled = true;
  connect(code);
});
