/**
 * The panel's Render section: size, filter and lights for a final image, a
 * Render button, and a dialog with the passes' progress, the image and a Save link.
 */
import { LIGHT_PRESETS } from '../render/render-settings.ts';
import { PASSES, type RenderResult } from '../render/hair-renderer.ts';

export interface RenderChoice { size: number; filter: 1 | 2 | 4; lights: string }

export function createRenderPanel(parent: HTMLElement, render: (choice: RenderChoice, progress: (pass: string, done: number) => Promise<void>) => Promise<RenderResult>): void {
  const select = (id: string, label: string, options: [string, string][], value: string) => {
    const wrap = document.createElement('label');
    wrap.className = 'choice';
    wrap.textContent = label;
    const s = document.createElement('select');
    s.id = id;
    for (const [v, text] of options) s.add(new Option(text, v, v === value, v === value));
    wrap.append(s);
    parent.append(wrap);
    return s;
  };
  const size = select('render-size', 'Size', [['256', '256 px'], ['512', '512 px'], ['1024', '1024 px'], ['2048', '2048 px']], '512');
  const filter = select('render-filter', 'Filter', [['1', '1×1'], ['2', '2×2'], ['4', '4×4']], '4');
  const lights = select('render-lights', 'Lights', Object.keys(LIGHT_PRESETS).map((k) => [k, k]), 'studio');
  const button = document.createElement('button');
  button.id = 'render';
  button.type = 'button';
  button.textContent = 'Render';
  parent.append(button);

  const dialog = document.createElement('dialog');
  dialog.id = 'render-dialog';
  dialog.innerHTML = '<p class="render-state"></p><progress max="1" value="0"></progress><img alt="The rendered image"><div class="render-actions"><a class="button" download="coif-render.png">Save PNG</a><button type="button">Close</button></div>';
  document.body.append(dialog);
  const state = dialog.querySelector('.render-state')!, bar = dialog.querySelector('progress')!;
  const image = dialog.querySelector('img')!, save = dialog.querySelector('a')!;
  dialog.querySelector('button')!.addEventListener('click', () => dialog.close());

  button.addEventListener('click', async () => {
    const choice: RenderChoice = { size: Number(size.value), filter: Number(filter.value) as 1 | 2 | 4, lights: lights.value };
    button.disabled = true;
    image.hidden = true;
    save.hidden = true;
    bar.hidden = false;
    bar.value = 0;
    state.textContent = `Rendering ${choice.size}×${choice.size} with a ${choice.filter}×${choice.filter} filter…`;
    dialog.showModal();
    const started = performance.now();
    try {
      const result = await render(choice, async (pass, done) => {
        bar.value = done / PASSES.length;
        state.textContent = `Rendering ${choice.size}×${choice.size}, ${choice.filter}×${choice.filter}: ${pass} done (${done} of ${PASSES.length})`;
        // Let the page draw the progress before the next pass.
        await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
      });
      const canvas = document.createElement('canvas');
      canvas.width = result.width; canvas.height = result.height;
      canvas.getContext('2d')!.putImageData(new ImageData(new Uint8ClampedArray(result.pixels), result.width, result.height), 0, 0);
      const url = canvas.toDataURL('image/png');
      image.src = url;
      save.href = url;
      image.hidden = false;
      save.hidden = false;
      bar.hidden = true;
      state.textContent = `${result.width}×${result.height}, ${choice.filter}×${choice.filter} filter, ${((performance.now() - started) / 1000).toFixed(1)} s`;
    } catch (e) {
      bar.hidden = true;
      state.textContent = `The render failed: ${(e as Error).message}`;
    } finally {
      button.disabled = false;
    }
  });
}
