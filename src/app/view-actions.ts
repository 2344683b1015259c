/**
 * The View menu's actions and the camera keys: shading, key hairs, hair and
 * wisp colours shown or not (the menu's check marks kept in step), the views
 * from the front, back, side and top, home, and orbiting by the arrow keys.
 */
import { Vector3 } from 'three';
import type { SlMenuItem } from '@shoelace-style/shoelace';
import type { Viewport } from './viewport.ts';

export function createViewActions(viewport: Viewport) {
  const menuItem = (value: string) => document.querySelector(`#view-menu sl-menu-item[value="${value}"]`) as SlMenuItem;
  viewport.onShading = (s) => { menuItem('rendered').checked = s === 'rendered'; };
  const setShading = (rendered: boolean) => { viewport.setShading(rendered ? 'rendered' : 'quick'); menuItem('rendered').checked = rendered; };
  const setKeyHairs = (v: boolean) => { viewport.setKeyHairsVisible(v); menuItem('keys').checked = v; };
  const setHairVisible = (v: boolean) => { viewport.setHairVisible(v); menuItem('hair').checked = v; };
  const viewFrom = (x: number, y: number, z: number) => {
    const c = viewport.controls, d = viewport.camera.position.distanceTo(c.target);
    viewport.camera.position.copy(c.target).addScaledVector(new Vector3(x, y, z).normalize(), d);
    c.update();
  };
  return {
    setHairVisible,
    menu: {
      rendered: () => setShading(viewport.shading === 'quick'),
      keys: () => setKeyHairs(!viewport.keyHairsVisible),
      hair: () => setHairVisible(!viewport.hairVisible),
      wisps: () => { viewport.setWispColours(!viewport.wispColours); menuItem('wisps').checked = viewport.wispColours; },
      front: () => viewFrom(0, 0, 1), back: () => viewFrom(0, 0, -1), side: () => viewFrom(1, 0, 0), top: () => viewFrom(0, 1, 0.001),
      home: () => { viewport.camera.position.set(42, 10, 78); viewport.controls.target.set(0, -3, 0); viewport.controls.update(); },
    },
    /** Turns the camera about the target: `dx` about the vertical, `dy` about the camera's right. */
    orbit(dx: number, dy: number): void {
      const c = viewport.controls, offset = viewport.camera.position.clone().sub(c.target);
      offset.applyAxisAngle(new Vector3(0, 1, 0), dx);
      const right = new Vector3().crossVectors(new Vector3(0, 1, 0), offset).normalize();
      offset.applyAxisAngle(right, dy);
      viewport.camera.position.copy(c.target).add(offset);
      c.update();
    },
  };
}
