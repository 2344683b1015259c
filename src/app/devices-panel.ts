/**
 * The Head & devices panel: the head's pose with Calibrate, the desktop rotor's
 * keys, pairing a phone or a tracker (a QR code and the code, the devices
 * paired), and Enter VR / AR where the browser offers them.
 */
import type { SlDialog } from '@shoelace-style/shoelace';
import type { LinkedDevice } from '../input/tracker-link.ts';
import type { XrMode } from '../input/webxr-styling.ts';
import { el } from './ui-kit.ts';

export interface DevicesActions {
  calibrate(): void;
  newCode(): void;
  /** Disconnects a paired device (by the relay's id). */
  drop(device: string): void;
  enterXr(mode: XrMode): void;
  exitXr(): void;
}

export function createDevicesPanel(host: HTMLElement, a: DevicesActions) {
  const pose = el('p', { id: 'head-pose', class: 'readout' });
  const calibrate = el('sl-button', { id: 'calibrate', size: 'small', title: 'Hold the physical head facing you (with a tracked tool, touch its tip to the crown) and press: the virtual head faces the front and follows from here' }, 'Calibrate');
  calibrate.addEventListener('click', a.calibrate);
  const pair = el('sl-button', { id: 'pair-open', size: 'small' }, el('sl-icon', { slot: 'prefix', name: 'phone' }), 'Pair a phone or tracker…');
  const xrButtons = el('div', { class: 'button-row', id: 'xr-buttons' });
  const devices = el('div', { id: 'devices', class: 'readout' }, 'No device paired');
  host.append(
    el('h3', {}, 'Head'), pose,
    el('div', { class: 'button-row' }, calibrate, pair), xrButtons, devices,
    el('p', { class: 'hint' }, 'Turn the head with the other hand: Q / E turn, R / F tilt (Shift: slower), a gamepad’s left stick, or Alt + wheel.'),
  );

  // ---- the pairing dialog
  const code = el('p', { id: 'pair-code', class: 'pair-code' }, '······');
  const qr = el('sl-qr-code', { id: 'pair-qr', size: 180, 'error-correction': 'M', hidden: true });
  const phoneHelp = el('p', { class: 'hint' });
  const newCode = el('sl-button', { size: 'small' }, 'New code');
  newCode.addEventListener('click', a.newCode);
  const close = el('sl-button', { slot: 'footer' }, 'Close');
  const dialog = el('sl-dialog', { id: 'pair-dialog', label: 'Pair a phone or tracker' },
    el('div', { class: 'pair' }, qr, el('div', {}, el('p', { class: 'hint' }, 'Pairing code'), code, newCode)),
    el('p', { class: 'hint' }, 'A code pairs one device, then the next code shows here; one unused for 5 minutes is replaced. A device that loses its connection may come back with its code for 2 minutes.'),
    phoneHelp,
    el('p', { class: 'hint' }, 'A tracker (Polhemus, OptiTrack, OpenTrack…) sends its poses to this server’s /relay with this code: see docs/tracker-protocol.md. For OpenTrack’s “UDP over network” output: ', el('code', {}, 'npx coif bridge opentrack --code CODE'), '.'),
    close) as SlDialog;
  document.body.append(dialog);
  pair.addEventListener('click', () => void dialog.show());
  close.addEventListener('click', () => void dialog.hide());

  return {
    showHead(angles: { yaw: number; pitch: number; roll: number }): void {
      pose.textContent = `Turned ${angles.yaw}° · tilted ${angles.pitch}°${angles.roll ? ` · rolled ${angles.roll}°` : ''}`;
    },
    showPairing(c: string | null, phoneUrls: string[]): void {
      code.textContent = c ?? 'offline';
      pair.toggleAttribute('disabled', c === null);
      pair.title = c === null ? 'The server’s relay cannot be reached (the app is not served by `npm start`?)' : '';
      const url = phoneUrls[0];
      qr.hidden = !url;
      if (url) qr.setAttribute('value', url);
      phoneHelp.textContent = url
        ? `Scan it with the phone, or open ${url.replace(/#.*/, '')} and type the code. Then turn the phone as you would turn the head (the browser will warn about the server's own certificate once: accept it).`
        : 'To use a phone as the rotor, start the server so that phones on your network can reach it: npm start -- --network';
    },
    /** The paired devices, each with a button that drops it. */
    showDevices(list: LinkedDevice[]): void {
      if (!list.length) { devices.replaceChildren('No device paired'); return; }
      devices.replaceChildren('Paired:', ...list.map((d) => {
        const drop = el('sl-button', { size: 'small', class: 'drop-device', 'data-device': d.id, title: `Disconnect ${d.name}; it pairs again only with a new code` }, 'Drop');
        drop.addEventListener('click', () => a.drop(d.id));
        return el('div', { class: 'button-row', 'data-device': d.id }, el('span', {}, `${d.name} (${d.id})`), drop);
      }));
    },
    offerXr(modes: XrMode[]): void {
      xrButtons.replaceChildren(...modes.map((m) => {
        const b = el('sl-button', { size: 'small', id: m === 'immersive-vr' ? 'enter-vr' : 'enter-ar' }, m === 'immersive-vr' ? 'Enter VR' : 'Enter AR (passthrough)');
        b.addEventListener('click', () => a.enterXr(m));
        return b;
      }));
    },
    showXr(active: boolean): void {
      for (const b of xrButtons.querySelectorAll('sl-button')) b.toggleAttribute('disabled', active);
    },
  };
}
