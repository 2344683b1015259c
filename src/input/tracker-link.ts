/**
 * The app's end of the tracker relay (see src/server/tracker-relay.ts): it
 * connects as the host, shows the pairing code it is given, and hands every
 * pose from a paired device on. It reconnects when the server comes back.
 */
import { parseHostMessage, type AppMessage, type PoseMessage } from './tracker-protocol.ts';

export interface LinkedDevice { id: string; name: string }

export interface TrackerLinkEvents {
  /** The code (and the phone page's addresses) to show; null while the server cannot be reached. */
  code(code: string | null, phoneUrls: string[]): void;
  devices(list: LinkedDevice[]): void;
  pose(msg: PoseMessage & { device: string }): void;
  /** A device left: whatever it held (a stroke, the head) is let go. */
  gone(device: string): void;
}

export class TrackerLink {
  private socket: WebSocket | null = null;
  private readonly devices = new Map<string, LinkedDevice>();
  private retry = 500;
  private closed = false;
  /** Messages from the server that failed their check (they are dropped). */
  refused = 0;

  /** `createSocket`: the browser's WebSocket; another with its interface (tests). */
  constructor(private readonly url: string, private readonly on: TrackerLinkEvents, private readonly createSocket = (u: string) => new WebSocket(u)) {
    this.connect();
  }

  /** A new code: devices already paired stay, new ones need the new code. */
  newCode(): void {
    this.send({ type: 'newCode' });
  }

  /** Disconnects a paired device; it pairs again only with a new code. */
  drop(device: string): void {
    this.send({ type: 'drop', device });
  }

  close(): void {
    this.closed = true;
    this.socket?.close();
  }

  private send(msg: AppMessage): void {
    if (this.socket && this.socket.readyState === this.socket.OPEN) this.socket.send(JSON.stringify(msg));
  }

  private connect(): void {
    const ws = this.createSocket(this.url);
    this.socket = ws;
    ws.onopen = () => { this.retry = 500; };
    ws.onmessage = (e: MessageEvent) => {
      let msg;
      try {
        msg = parseHostMessage(String(e.data));
      } catch (err) {
        this.refused++;
        console.warn('tracker relay: a message was refused:', (err as Error).message);
        return;
      }
      switch (msg.type) {
        case 'code': this.on.code(msg.code, msg.phoneUrls); break;
        case 'device':
          if (msg.state === 'connected') this.devices.set(msg.device, { id: msg.device, name: msg.name });
          else { this.devices.delete(msg.device); this.on.gone(msg.device); }
          this.on.devices([...this.devices.values()]);
          break;
        case 'pose': if (this.devices.has(msg.device)) this.on.pose(msg); break;
        case 'rejected': console.warn('tracker relay:', msg.reason); break;
      }
    };
    ws.onclose = () => {
      for (const id of this.devices.keys()) this.on.gone(id);
      this.devices.clear();
      this.on.devices([]);
      this.on.code(null, []);
      if (this.closed) return;
      setTimeout(() => this.connect(), this.retry);
      this.retry = Math.min(this.retry * 2, 10_000);
    };
  }
}
