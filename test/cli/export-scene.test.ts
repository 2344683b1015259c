/**
 * `coif export --scene`: the stage it writes holds the camera and lights asked
 * for with coif render's options, and each bad value is refused naming its
 * option, with nothing written (a file already there is left as it was).
 */
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { coif, failsHere, failureLine } from './run-coif.ts';

const dir = mkdtempSync(join(tmpdir(), 'coif-scene-'));
const STYLE = 'examples/braid.coif.json';

describe('coif export --scene', () => {
  it('writes one camera where --camera, --target and --fov put it, and the lights of --lights', async () => {
    const out = join(dir, 'key.usda');
    const { stdout } = await coif('export', STYLE, '--scene', out, '--hairs', '1500', '--lights', 'key', '--camera', '0,10,60', '--target', '0,10,0', '--fov', '40', '--size', '640x480');
    expect(stdout).toMatch(/^exported the scene to .*key\.usda \([\d,]+ bytes\): \d+ strands, the head, the camera and 1 light \(cm, y up\)$/m);
    const t = readFileSync(out, 'utf8');
    expect(t.match(/def Camera /g)).toHaveLength(1);
    expect(t.match(/def DistantLight /g)).toHaveLength(1);
    // Looking down -z from (0, 10, 60): the camera's axes are the identity's.
    expect(t).toContain('matrix4d xformOp:transform = ( (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 10, 60, 1) )');
    const focal = Number(/float focalLength = ([\d.]+)/.exec(t)![1]);
    expect(2 * Math.atan(12 / focal) * 180 / Math.PI).toBeCloseTo(40, 4);
    expect(t).toContain('uniform int2 resolution = (640, 480)');
    expect(t).toContain('float horizontalAperture = 32');
  });

  it('gives the hair the fibre asked for with --melanin, --redness, --roughness and the rest', async () => {
    const out = join(dir, 'fibre.usda');
    await coif('export', STYLE, '--scene', out, '--hairs', '1500', '--melanin', '0.3', '--redness', '0.25', '--roughness', '0.6', '--radial-roughness', '0.45',
      '--cuticle-tilt', '3', '--ior', '1.6', '--melanin-variation', '0', '--roughness-variation', '0');
    const t = readFileSync(out, 'utf8');
    const primvar = (name: string) => Number(new RegExp(`primvars:${name} = \\[?([\\d.]+)`).exec(t)?.[1]);
    expect(primvar('melanin')).toBeCloseTo(0.3, 5);
    expect(primvar('melaninRedness')).toBeCloseTo(0.25, 5);
    expect(primvar('roughness')).toBeCloseTo(0.6, 5);
    expect(primvar('radialRoughness')).toBeCloseTo(0.45, 5);
    expect(primvar('ior')).toBeCloseTo(1.6, 5);
  });

  it('refuses each bad value naming its option, and writes nothing', async () => {
    const out = join(dir, 'bad.usda');
    const cases: [string[], RegExp][] = [
      [['--fov', '500'], /--fov must be a number of degrees between 1 and 170 \(got "500"\)/],
      [['--lights', 'disco'], /--lights must be one of studio, backlit, key \(got "disco"\)/],
      [['--hair-color', 'red'], /--hair-color must be a colour written #rrggbb \(got "red"\)/],
      [['--melanin', 'dark'], /--melanin must be a number \(got "dark"\)/],
      [['--roughness', '2'], /--roughness must be .*0.*1/],
      [['--tip-melanin', '0.4'], /--tip-melanin needs melanin \(the root's\) beside it/],
      [['--camera', '1,2'], /--camera must be three numbers X,Y,Z in cm \(got "1,2"\)/],
      [['--size', '0x5'], /--size must be WIDTHxHEIGHT in pixels, each 1 to 8192 \(got "0x5"\)/],
      [['--camera', '0,50,0', '--target', '0,0,0'], /--camera 0,50,0 and --target 0,0,0: the camera looks straight along its up direction/],
      [['--camera', '1,2,3', '--target', '1,2,3'], /--camera 1,2,3 and --target 1,2,3: the camera is at its target/],
      [['--head-out', 'glb'], /--head-out: the scene holds the head; leave it out/],
      [['--format', 'abc'], /--format: a scene is USD \(got "abc"\)/],
      [['-o', join(dir, 'x.usda')], /-o and --scene: give one/],
      [['--specular', '#ffffff', '--background', '#000000'], /--specular, --background: a scene has no highlight colour nor backdrop/],
    ];
    for (const [args, message] of cases) {
      const r = await failsHere('export', STYLE, '--scene', out, ...args);
      expect(r.code, args.join(' ')).toBe(2);
      expect(failureLine(r.stderr)).toMatch(message);
    }
    const r = await failsHere('export', STYLE, '--scene', join(dir, 'scene.obj'));
    expect(failureLine(r.stderr)).toMatch(/--scene .*scene\.obj: a scene is written as USD text, FILE\.usda$/);
    expect(existsSync(out) || existsSync(join(dir, 'x.usda'))).toBe(false);
  });

  it('refuses the look options without --scene', async () => {
    const r = await failsHere('export', STYLE, '-o', join(dir, 'hair.usda'), '--lights', 'key', '--fov', '20');
    expect(r.code).toBe(2);
    expect(failureLine(r.stderr)).toMatch(/--lights, --fov: only a scene \(--scene FILE\.usda\) has a camera, lights and a look$/);
  });

  it('leaves a file already there as it was when the export fails', async () => {
    const out = join(dir, 'kept.usda');
    writeFileSync(out, 'before');
    // --hairs is checked against the head's hair area, once the style is read.
    const r = await failsHere('export', STYLE, '--scene', out, '--hairs', '300');
    expect(failureLine(r.stderr)).toMatch(/--hairs must be between/);
    expect(readFileSync(out, 'utf8')).toBe('before');
    const missing = await failsHere('export', STYLE, '--scene', join(dir, 'no', 'such.usda'));
    expect(failureLine(missing.stderr)).toMatch(/such\.usda: cannot write it: the folder .*no does not exist$/);
  });
});
