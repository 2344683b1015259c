import { describe, expect, it } from 'vitest';
import { MotionRecorder } from '../../src/app/motion-recorder.ts';
import { MAX_SAMPLES, parseHeadMotion } from '../../src/physics/head-motion.ts';

const turned = (deg: number) => [0, Math.sin((deg * Math.PI) / 360), 0, Math.cos((deg * Math.PI) / 360)];

describe('recording the head\'s motion', () => {
  it('records a pose a frame from the first frame\'s time, skipping frames at the same instant, as a valid head motion kept as the last', () => {
    const r = new MotionRecorder();
    r.frame(5, turned(0)); // not recording yet
    r.begin();
    expect(r.recording).toBe(true);
    [[1000, 10], [1016, 12], [1016, 13], [1050, 20]].forEach(([t, deg]) => r.frame(t, turned(deg)));
    const m = r.end()!;
    expect(r.recording).toBe(false);
    expect(r.last).toBe(m);
    expect(m).toMatchObject({ name: 'head-motion.json', seconds: 0.05, samples: 3 });
    const samples = parseHeadMotion(m.text, m.name);
    expect(samples.map((s) => s.t)).toEqual([0, 0.016, 0.05]);
    expect(samples[2]).toEqual({ t: 0.05, q: turned(20), p: [0, 0, 0] });
  });

  it('ends with nothing when no frame came, keeping the last recording', () => {
    const r = new MotionRecorder();
    r.begin();
    r.frame(0, turned(0));
    const first = r.end();
    r.begin();
    expect(r.end()).toBeNull();
    expect(r.last).toBe(first);
  });

  it('stops taking poses at MAX_SAMPLES and says so once', () => {
    const r = new MotionRecorder();
    let full = 0;
    r.onFull = () => full++;
    r.begin();
    for (let i = 0; i <= MAX_SAMPLES + 10; i++) r.frame(i, turned(0));
    expect(full).toBe(1);
    expect(r.end()!.samples).toBe(MAX_SAMPLES);
  });
});
