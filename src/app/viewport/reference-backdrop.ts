/**
 * Reference photos behind the head: each a textured plane in the head frame
 * across its view's axis (front seen from +z, side from +x, back from -z, as
 * the View menu's views look), through the origin, so that its size in cm is
 * the head's at the head. It is drawn before anything else and writes no depth:
 * the head and the hair always cover it. It shows while the camera looks along
 * its axis, and fades out as the view turns away. Final renders and exports
 * draw from the editor's data, never this scene, so they leave it out.
 */
import {
  CustomBlending, type Group, Mesh, MeshBasicMaterial, OneMinusSrcAlphaFactor, PlaneGeometry, SRGBColorSpace, SrcAlphaFactor, Texture, Vector3,
} from 'three';
import { REFERENCE_VIEWS, type ReferenceImage, type ReferenceView } from '../../style/style-document.ts';

/** Each view's plane faces the camera of that view: its normal, and its turn about the vertical (its +x is the view's right). */
const FACING: Record<ReferenceView, { normal: Vector3; turn: number }> = {
  front: { normal: new Vector3(0, 0, 1), turn: 0 },
  side: { normal: new Vector3(1, 0, 0), turn: Math.PI / 2 },
  back: { normal: new Vector3(0, 0, -1), turn: Math.PI },
};
/** Fully shown while the view is within this angle of the axis, gone beyond FADED (radians). */
const SHOWN = (25 * Math.PI) / 180;
const FADED = (35 * Math.PI) / 180;

/** A reference as the view shows it: the document's settings and the decoded image (oriented as the file says). */
export interface BackdropLayer { settings: ReferenceImage; image: ImageBitmap }

interface Plane { mesh: Mesh<PlaneGeometry, MeshBasicMaterial>; image: ImageBitmap; settings: ReferenceImage }

export class ReferenceBackdrop {
  private readonly planes = new Map<ReferenceView, Plane>();
  private readonly geometry = new PlaneGeometry(1, 1);

  constructor(private readonly parent: Group) {}

  /** Shows `layer` in its view, or nothing there (null); the image stays its owner's (it is not closed here). */
  set(view: ReferenceView, layer: BackdropLayer | null): void {
    let plane = this.planes.get(view);
    if (plane && (!layer || layer.image !== plane.image)) {
      this.parent.remove(plane.mesh);
      plane.mesh.material.map?.dispose();
      plane.mesh.material.dispose();
      this.planes.delete(view);
      plane = undefined;
    }
    if (!layer) return;
    if (!plane) {
      const texture = new Texture(layer.image);
      texture.colorSpace = SRGBColorSpace;
      // An ImageBitmap is uploaded unflipped (its first row is the top): the plane reads it upside down.
      texture.flipY = false;
      texture.repeat.y = -1;
      texture.offset.y = 1;
      texture.needsUpdate = true;
      // Opaque-listed (drawn before all that is transparent), first of all by its order, blended by hand.
      const material = new MeshBasicMaterial({
        map: texture, transparent: false, blending: CustomBlending, blendSrc: SrcAlphaFactor, blendDst: OneMinusSrcAlphaFactor,
        depthTest: false, depthWrite: false, toneMapped: false,
      });
      const mesh = new Mesh(this.geometry, material);
      mesh.renderOrder = -1000;
      mesh.name = `reference ${view}`;
      plane = { mesh, image: layer.image, settings: layer.settings };
      this.planes.set(view, plane);
      this.parent.add(mesh);
    }
    plane.settings = { ...layer.settings };
    const { scale, offset } = plane.settings, { turn } = FACING[view];
    const width = (scale * layer.image.width) / Math.max(1, layer.image.height);
    plane.mesh.scale.set(width, scale, 1);
    plane.mesh.rotation.set(0, turn, 0);
    // The offset is right and up as the view sees it: along the plane's own x and y.
    plane.mesh.position.set(Math.cos(turn) * offset[0], offset[1], -Math.sin(turn) * offset[0]);
  }

  /**
   * Fades each plane by how squarely the view looks along its axis (`forward`:
   * the camera's direction in the head frame; null: none shows, as in a
   * headset); returns whether any shows.
   */
  aim(forward: Vector3 | null): boolean {
    let any = false;
    for (const view of REFERENCE_VIEWS) {
      const plane = this.planes.get(view);
      if (!plane) continue;
      const angle = forward ? Math.acos(Math.min(1, Math.max(-1, -forward.dot(FACING[view].normal)))) : Math.PI;
      const fade = Math.min(1, Math.max(0, (FADED - angle) / (FADED - SHOWN)));
      const opacity = plane.settings.visible ? plane.settings.opacity * fade : 0;
      plane.mesh.visible = opacity > 0;
      plane.mesh.material.opacity = opacity;
      any ||= plane.mesh.visible;
    }
    return any;
  }
}
