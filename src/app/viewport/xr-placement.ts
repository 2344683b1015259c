/**
 * The head placed for a headset and back: in XR the head frame's centimetres
 * become metres at life size, in front of the user at a hairdresser's working
 * height, and the desktop view (camera, orbit target, shading) comes back as it was.
 */
import type { Group, PerspectiveCamera, Quaternion, Vector3 } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { Shading } from '../viewport.ts';

export class XrPlacer {
  private viewBefore: { position: Vector3; quaternion: Quaternion; target: Vector3; shading: Shading } | null = null;

  constructor(private readonly camera: PerspectiveCamera, private readonly controls: OrbitControls, private readonly model: Group) {}

  /** Places the model for XR (`on`) or back; returns the shading to show: quick lines in XR, where each eye is drawn apart. */
  place(on: boolean, shading: Shading): Shading {
    const { camera, controls, model } = this;
    // The headset moves the camera (in metres): the desktop view comes back as it was.
    if (on) this.viewBefore = { position: camera.position.clone(), quaternion: camera.quaternion.clone(), target: controls.target.clone(), shading };
    else if (this.viewBefore) {
      camera.position.copy(this.viewBefore.position);
      camera.quaternion.copy(this.viewBefore.quaternion);
      controls.target.copy(this.viewBefore.target);
      controls.update();
    }
    model.scale.setScalar(on ? 0.01 : 1);
    model.position.set(0, on ? 1.35 : 0, on ? -0.45 : 0);
    // The headset's views take their depth range from the camera: metres there, centimetres here.
    camera.near = on ? 0.02 : 1;
    camera.far = on ? 20 : 1000;
    camera.updateProjectionMatrix();
    model.updateMatrixWorld();
    return on ? 'quick' : this.viewBefore?.shading ?? shading;
  }
}
