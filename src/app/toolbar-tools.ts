/** The toolbar's tools: name, icon, shortcut key and what each does, for the buttons, tooltips and keys. */
import type { ToolName } from '../tools/tool-params.ts';

export type AppTool = ToolName | 'select' | 'camera' | 'scalp';

export interface ToolInfo {
  id: AppTool;
  label: string;
  icon: string;
  /** The key that picks it: a digit, or a letter (shown as a capital). */
  key: string;
  help: string;
}

export const TOOLBAR: ToolInfo[] = [
  { id: 'select', label: 'Select', icon: 'cursor', key: '1', help: 'Paint the scalp to choose which hair the tools may change' },
  { id: 'comb', label: 'Comb', icon: 'distribute-vertical', key: '2', help: 'Drag across the hair: it follows the comb' },
  { id: 'scissors', label: 'Scissors', icon: 'scissors', key: '3', help: 'Draw the cut line across the hair; the blade runs through the view' },
  { id: 'curler', label: 'Curler', icon: 'tornado', key: '4', help: 'Click or drag over hair to curl it from there to the tips' },
  { id: 'dryer', label: 'Dryer', icon: 'wind', key: '5', help: 'Drag: blows the hair away from you, strongest close to the nozzle' },
  { id: 'brush', label: 'Round brush', icon: 'brush', key: '6', help: 'Drag: the hair turns about the brush barrel' },
  { id: 'fluff', label: 'Fluff', icon: 'hurricane', key: '7', help: 'Click or drag to add volume and disorder' },
  { id: 'grab', label: 'Grab', icon: 'hand-index', key: 'G', help: 'Drag hair: the lock under the pointer follows, its tips most (snake hook)' },
  { id: 'length', label: 'Grow / shrink', icon: 'arrows-vertical', key: 'L', help: 'Click or drag over hair to lengthen it (a negative rate shortens it); nothing is cut' },
  { id: 'puff', label: 'Puff', icon: 'cloud', key: 'U', help: 'Click or drag near the roots: the hair lifts off the scalp, for volume' },
  { id: 'smooth', label: 'Smooth', icon: 'water', key: 'S', help: 'Click or drag over hair to relax kinks and noise along it' },
  { id: 'clump', label: 'Clump', icon: 'funnel', key: 'C', help: 'Click or drag to pull the strands of each lock together (or toward the brush’s centre)' },
  { id: 'part', label: 'Part', icon: 'signpost-split', key: 'T', help: 'Draw a parting line on the scalp: the hair on each side flows away from it, and regrows' },
  { id: 'add', label: 'Add hair', icon: 'plus-circle', key: 'A', help: 'Dab the scalp to grow hair there; the hair regrows' },
  { id: 'delete', label: 'Delete hair', icon: 'eraser', key: 'D', help: 'Dab the scalp to take the hair there away (locked and unselected hair stays); the hair regrows' },
  { id: 'braid', label: 'Braid', icon: 'link-45deg', key: '8', help: 'Choose three parts of the hair, then weave them' },
  { id: 'scalp', label: 'Scalp', icon: 'palette2', key: '0', help: 'Paint where hair grows and its regions, or drag to set a region’s growth direction; the hair regrows' },
  { id: 'camera', label: 'Camera', icon: 'camera', key: '9', help: 'Drag to orbit, right-drag to pan, wheel to zoom (with any tool: right- or middle-drag orbits, Shift pans)' },
];

/** Tooltips for the tools' parameters (TOOL_PARAMS holds their ranges). */
export const PARAM_HELP: Record<string, string> = {
  radius: 'Reach of the tool',
  strength: 'How strongly the hair follows the tool',
  falloff: 'How the effect fades toward the edge of the reach',
  blade: 'Sweep: a blade swept along the line; plane: a cutting disc',
  curlRadius: 'Radius of the curl',
  angle: 'Turn per hair node: smaller is a looser curl',
  shape: 'Helix (spiral), wave (flat) or ringlet (narrowing spiral)',
  cone: 'Half-angle of the air stream',
  core: 'Radius of the brush barrel',
  min: 'Smallest random displacement',
  max: 'Largest random displacement',
  seed: 'Random seed: the same seed gives the same fluff',
  width: 'Half-width of the braid',
  period: 'Braid length for one full turn',
  start: 'Where the braid starts, along the middle part from its root',
  length: 'Length of the woven part',
  tightness: 'How tightly the three parts are bundled',
  tie: 'Length of the tie that closes the braid',
  rate: 'How much the hair grows with each step of the stroke; below 0 it shrinks',
  shrink: 'Trim: the hair shortens along its path; scale: its whole shape, smaller, toward the root',
  mode: 'Key: strands draw together about each lock’s key hair; centre: the hair draws in toward the brush’s centre',
  steps: 'How long the hair falls and sways (steps of 1/60 s) before it keeps its shape',
  bend: 'Stiffness toward the shape it had: 0 hangs limp',
  volume: 'How much the hair keeps its volume against itself',
};

/** The tools with parameters in TOOL_PARAMS (the styling tools and the braid). */
export function isHairTool(t: AppTool): t is ToolName {
  return t !== 'select' && t !== 'camera' && t !== 'scalp';
}
