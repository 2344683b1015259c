/**
 * The scalp being edited (the hair area per head triangle, the growth
 * directions) ahead of the hair regrown from it: dabs land here at once, and
 * the session takes the draft when the hair regrows (see ScalpEdit). Hair that
 * a dab must keep is that of the session's groom, which the draft's dabs do not change until then.
 */
import { REGION_NAMES } from '../core/hair-area.ts';
import type { HairArea } from '../core/hair-area.ts';
import { validateGrowthDirections, type GrowthDirections } from '../core/growth-direction.ts';
import type { Vec3 } from '../core/vec3.ts';
import type { Parting } from '../core/parting.ts';
import type { ScalpEdit } from '../style/style-document.ts';
import type { Regrowth } from '../style/operation-label.ts';
import type { StyleSession } from '../style/style-session.ts';
import { hairAreaOf, heldTriangles, paintScalp, regionPerTriangle } from '../tools/scalp-paint.ts';
import type { KeepHair } from './editor-protocol.ts';

export class ScalpDraft {
  /** Per head triangle (see paintScalp); null until the first dab since the draft was cleared. */
  private area: Int8Array | null = null;
  private growth: GrowthDirections | null = null;
  /** What was drafted since the hair last regrew from the draft, for the history. */
  private changes: Regrowth[] = [];

  /** Back to the session's own scalp. */
  clear(): void {
    this.area = null;
    this.growth = null;
    this.changes = [];
  }

  /** What was drafted since the hair last regrew from the draft, for the history's name of it (regrowthLabel); the next regrowth starts a new list. */
  takeChanges(): Regrowth[] {
    const changes = this.changes;
    this.changes = [];
    return changes;
  }

  /** A dab of the scalp brush (head frame, cm); whether it changed anything. */
  paint(s: StyleSession, mode: 'add' | 'remove' | 'region', centre: Vec3, radius: number, region?: number, keep?: KeepHair): boolean {
    this.area ??= regionPerTriangle(s.prepared.head, s.prepared.hairArea);
    const held = keep ? heldTriangles(s.groom, this.area.length, keep.selection) : undefined;
    if (!(paintScalp(s.prepared.head, this.area, mode, centre, radius, region, held) > 0)) return false;
    this.changes.push(mode);
    return true;
  }

  /** Region `region` leans toward `dir` (head frame); a bad one throws and leaves the draft as it was. */
  lean(s: StyleSession, region: number, dir: Vec3): void {
    if (!(region >= 0 && region < REGION_NAMES.length)) throw new Error(`no region ${region}`);
    const next = structuredClone(this.growth ?? s.prepared.directions);
    next.regions[region] = { dir, weight: 0.9 };
    validateGrowthDirections(next);
    if (!(Math.hypot(...dir) > 0)) throw new Error('a growth direction must not be zero');
    this.growth = next;
    this.changes.push('lean');
  }

  /** A parting line on the scalp, or (null) none at all; a bad one throws and leaves the draft as it was. */
  part(s: StyleSession, part: Parting | null): void {
    const next = structuredClone(this.growth ?? s.prepared.directions);
    next.parts = part ? [...next.parts ?? [], part] : [];
    validateGrowthDirections(next);
    this.growth = next;
    this.changes.push(part ? 'part' : 'unpart');
  }

  /** The hair area and growth as drafted on `s`'s scalp. */
  current(s: StyleSession): { area: HairArea; growth: GrowthDirections } {
    return { area: this.area ? hairAreaOf(this.area) : s.prepared.hairArea, growth: this.growth ?? s.prepared.directions };
  }

  /** The draft as the session's scalp edit; throws where no hair would grow. */
  edit(s: StyleSession): ScalpEdit {
    const area = hairAreaOf(this.area ?? regionPerTriangle(s.prepared.head, s.prepared.hairArea));
    if (!area.triangles.length) throw new Error('the hair area is empty: paint some scalp in');
    return { area: { triangles: Array.from(area.triangles), regions: Array.from(area.regions) }, growth: this.growth ?? s.prepared.directions };
  }
}
