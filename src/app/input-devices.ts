/**
 * The app's input devices, all behind the one input layer (src/input): the
 * mouse styles in the view; keys, a gamepad stick or Alt+wheel turn the head
 * (the desktop rotor); a paired phone or tracker streams through the server's
 * relay; a headset styles in WebXR. Each gives a head pose, a tool pose and
 * buttons, and the same ToolDriver turns those into strokes.
 */
import { Vector3 } from 'three';
import { HeadRotor } from '../input/head-rotor.ts';
import { HandRotor } from '../input/hand-rotor.ts';
import { attachMouseTool } from '../input/mouse-tool.ts';
import { SixDofTool } from '../input/six-dof-tool.ts';
import { ToolDriver, ToolHold, type ToolTarget } from '../input/tool-driver.ts';
import { TrackerInput } from '../input/tracker-input.ts';
import { TrackerLink } from '../input/tracker-link.ts';
import { XrStyling, type XrMode } from '../input/webxr-styling.ts';
import { createDevicesPanel } from './devices-panel.ts';
import type { Viewport } from './viewport.ts';

export interface InputWiring {
  apply: ToolTarget;
  /** What a tracked tool's select button does. */
  select: ToolTarget;
  reach(): number;
  notify(variant: 'primary' | 'warning' | 'danger', title: string, text: string): void;
}

/** Latencies kept for the benchmark, ms. */
const KEEP = 2000;

export function createInputDevices(viewport: Viewport, panelHost: HTMLElement, wiring: InputWiring) {
  const rotor = new HeadRotor();
  rotor.onChange = () => { viewport.setHeadOrientation(rotor.orientation); panel.showHead(rotor.angles()); };

  // One tool at a time, whichever device holds it.
  const hold = new ToolHold();
  const mouse = new ToolDriver(wiring.apply, hold);
  attachMouseTool(viewport, { mode: wiring.apply.mode, reach: wiring.reach }, mouse);

  const surface = {
    nearestHeadPoint: (p: Vector3, within: number) => viewport.nearestHeadPoint(p, within),
    showTool: (pose: Parameters<Viewport['showTool']>[0]) => viewport.showTool(pose, wiring.reach()),
  };
  const trackedTool = new SixDofTool(new ToolDriver(wiring.apply, hold), new ToolDriver(wiring.select, hold), surface);
  const tracker = new TrackerInput(rotor, trackedTool);
  const poseLatency: number[] = [], frameLatency: number[] = [];
  const keep = (list: number[], v: number) => { list.push(v); if (list.length > KEEP) list.splice(0, KEEP / 2); };
  const now = () => performance.timeOrigin + performance.now();

  const relayUrl = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/relay?host`;
  let pairing: { code: string | null; phoneUrls: string[] } = { code: null, phoneUrls: [] };
  const link = new TrackerLink(relayUrl, {
    code: (code, phoneUrls) => { pairing = { code, phoneUrls }; panel.showPairing(code, phoneUrls); },
    devices: (list) => panel.showDevices(list),
    pose: (msg) => {
      tracker.pose(msg);
      if (msg.role !== 'head') return;
      // The head's pose is set now; the frame that shows it is drawn at the next animation frame.
      keep(poseLatency, now() - msg.t);
      requestAnimationFrame(() => keep(frameLatency, now() - msg.t));
    },
    gone: (device) => tracker.gone(device),
  });

  const hand = new HandRotor(rotor, () => new Vector3(1, 0, 0).applyQuaternion(viewport.camera.quaternion));
  // Before the view's own wheel (zoom): Alt+wheel is the knob.
  viewport.element.parentElement!.addEventListener('wheel', (e) => {
    if (hand.wheel(e)) { e.preventDefault(); e.stopPropagation(); }
  }, { capture: true, passive: false });

  const xrTool = new SixDofTool(new ToolDriver(wiring.apply, hold), new ToolDriver(wiring.select, hold), surface);
  const xr = new XrStyling(viewport.renderer, rotor, xrTool, viewport);
  xr.onSession = (active) => panel.showXr(active);
  viewport.onFrame = (_time, frame) => {
    // The keys' own clock: they are integrated from their events' performance.now().
    hand.update(performance.now());
    xr.update(frame);
  };

  const calibrate = () => {
    rotor.calibrate();
    // With a tracked tool, its tip is taken to touch the crown as the head is calibrated.
    const crown = viewport.crown();
    if (tracker.hasTool && crown && tracker.calibrateTool(crown)) wiring.notify('primary', 'Calibrated', 'The head faces the front, and the tool’s tip is at the crown.');
  };
  const enterXr = async (mode: XrMode) => {
    try {
      await xr.enter(mode);
    } catch (e) {
      wiring.notify('danger', 'Could not start VR', `${(e as Error).message}.`);
    }
  };
  const panel = createDevicesPanel(panelHost, { calibrate, newCode: () => link.newCode(), drop: (device) => link.drop(device), enterXr, exitXr: () => void xr.exit() });
  panel.showHead(rotor.angles());
  void offerXr(panel);

  return {
    /** Escape: the stroke in progress, from any device, is rolled back. */
    cancel() { mouse.cancel(); trackedTool.cancel(); xrTool.cancel(); },
    /** The pose (head frame) of the tool held down now, by whichever device holds it; null while none is. */
    heldTool: () => hold.holder?.held ?? null,
    /** For tests and scripting (window.coif). */
    hooks: {
      headPose: () => ({ ...rotor.angles(), q: rotor.orientation.toArray() }),
      pairing: () => pairing,
      trackerLatency: () => ({ pose: [...poseLatency], frame: [...frameLatency] }),
      calibrate,
      enterXr: (mode: XrMode = 'immersive-vr') => xr.enter(mode),
      xrActive: () => xr.active,
    },
  };
}

/** The Enter VR / AR buttons, where the browser offers them; ?xr=emulate installs an emulated headset (IWER) to try them without one. */
async function offerXr(panel: ReturnType<typeof createDevicesPanel>): Promise<void> {
  if (new URLSearchParams(location.search).get('xr') === 'emulate') {
    const { XRDevice, metaQuest3 } = await import('iwer');
    const device = new XRDevice(metaQuest3);
    // Chromium has a WebXR of its own (with no headset): the emulation must replace it.
    device.installRuntime({ forceInstall: true });
    (window as unknown as { xrDevice: unknown }).xrDevice = device;
  }
  panel.offerXr(await XrStyling.modes());
}
