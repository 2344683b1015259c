/**
 * Never losing work, in the real app: saved work that cannot be restored is
 * kept (style, head and hair) until the user discards it; unreadable storage
 * is not written over; every failed autosave is reported and the warning goes
 * after a save that succeeds; one tab autosaves and the other is told; and
 * unsaved work is not replaced without asking.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { startApp, type AppHarness } from './app-harness.ts';
import { reloadSaved, settle, state } from './page-steps.ts';
import { hasShared, PEER } from '../shared-assets.ts';
import { join } from 'node:path';
import { mkdirSync } from 'node:fs';
import { PNG } from 'pngjs';


/** A record of the app's autosave store (IndexedDB "coif", store "autosave"), or every key with `key` undefined. */
function readStore(page: Page, key?: string): Promise<unknown> {
  return page.evaluate((k) => new Promise((resolve, reject) => {
    const open = indexedDB.open('coif');
    open.onsuccess = () => {
      const s = open.result.transaction('autosave', 'readonly').objectStore('autosave');
      // By cursor: a test may have made get() refuse, as a broken database does.
      const req = k === undefined ? s.getAllKeys() : s.openCursor(k);
      req.onsuccess = () => resolve(k === undefined ? req.result : (req.result as IDBCursorWithValue | null)?.value);
      req.onerror = () => reject(req.error);
    };
    open.onerror = () => reject(open.error);
  }), key);
}
function writeStore(page: Page, records: Record<string, unknown>, remove: string[] = []): Promise<void> {
  return page.evaluate(([recs, gone]) => new Promise<void>((resolve, reject) => {
    const open = indexedDB.open('coif');
    open.onsuccess = () => {
      const tx = open.result.transaction('autosave', 'readwrite');
      for (const [k, v] of Object.entries(recs)) tx.objectStore('autosave').put(v, k);
      for (const k of gone) tx.objectStore('autosave').delete(k);
      tx.oncomplete = () => resolve();
      tx.onerror = () => reject(tx.error);
    };
    open.onerror = () => reject(open.error);
  }), [records, remove] as const);
}
const setParams = (page: Page, p: object) => page.evaluate((q) => window.coif.setParams(q), p);
const savedStyle = async (page: Page) => ((await readStore(page, 'style')) as { style: string } | undefined)?.style;
const notices = (page: Page, title: string) => page.locator('sl-alert[open]', { hasText: title });
/**
 * The address each test opens the app at: fresh hair of 8 pores/cm² (about
 * 4,700 strands), not the default's 136 (80,000), as each regrowth and frame
 * on the software GPU costs in proportion; the densities the tests set (10 and
 * up) differ from it.
 */
const FRESH = '?density=8';

describe('never losing work', () => {
  let app: AppHarness;
  beforeAll(async () => { app = await startApp(); });
  afterAll(async () => { await app?.close(); });

  it('keeps saved work whose files storage lost, offers all of it, and lets it go only when discarded', async () => {
    // The fresh hair a reload grows (FRESH's) must differ from the style saved here.
    const page = await app.open(FRESH);
    await settle(page);
    await setParams(page, { density: 10 });
    await settle(page);
    const style = await savedStyle(page);
    // The style names a head and imported hair; storage still has the head but lost the strand file.
    const headBytes = [...new TextEncoder().encode('a head the style was made on')];
    await page.evaluate((bytes) => new Promise<void>((resolve, reject) => {
      const open = indexedDB.open('coif');
      open.onsuccess = () => {
        const tx = open.result.transaction('autosave', 'readwrite');
        tx.objectStore('autosave').put({ name: 'bust.glb', bytes: new Uint8Array(bytes).buffer }, 'head');
        tx.oncomplete = () => resolve();
        tx.onerror = () => reject(tx.error);
      };
    }), headBytes);
    await writeStore(page, { style: { style, head: 'bust.glb', hair: 'bangs.hair', savedAt: 1, operations: 3 } }, ['hair']);
    await page.reload();
    await settle(page);

    const notice = notices(page, 'could not be restored').first();
    await expect.poll(() => notice.textContent()).toContain('storage no longer holds its strand file bangs.hair');
    expect((await state(page)).autosave).toMatchObject({ writer: true, paused: null, unrestored: 1 });
    // Every piece is offered: the style as it was saved, and the head file, byte for byte.
    const fetched = (name: string) => notice.locator(`a[download="${name}"]`).evaluate(async (a) => [...new Uint8Array(await (await fetch((a as HTMLAnchorElement).href)).arrayBuffer())]);
    expect(new TextDecoder().decode(new Uint8Array(await fetched('unrestored.coif.json')))).toBe(style);
    expect(await fetched('bust.glb')).toEqual(headBytes);
    // Fresh hair was autosaved over the slot, but the work is kept aside, and offered again after a reload.
    await expect.poll(() => savedStyle(page)).not.toBe(style);
    await page.reload();
    await settle(page);
    await expect.poll(() => notices(page, 'Saved work that could not be restored').count()).toBe(1);
    const kept = ((await readStore(page)) as string[]).filter((k) => k.startsWith('unrestored:'));
    expect(kept).toHaveLength(1);
    expect(await readStore(page, kept[0])).toMatchObject({ style, reason: 'storage no longer holds its strand file bangs.hair', head: { name: 'bust.glb' } });
    // Discarded, it is gone for good.
    await notices(page, 'Saved work that could not be restored').locator('#unrestored-discard').click();
    await expect.poll(async () => ((await readStore(page)) as string[]).filter((k) => k.startsWith('unrestored:'))).toEqual([]);
    expect(await notices(page, 'could not be restored').count()).toBe(0);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
    await page.close();
  });

  it.skipIf(!hasShared)('tries work set aside again: once back, its style and strand file are autosaved before the record goes', async () => {
    const page = await app.open(FRESH);
    await settle(page);
    await page.locator('#hair-file').setInputFiles(join(PEER, 'Bangs_100.hair'));
    await page.locator('#import').click();
    await page.waitForFunction(() => window.coif.state().strands === 100, undefined, { timeout: 60_000 });
    await settle(page);
    const style = await savedStyle(page);
    expect(await readStore(page, 'hair')).toMatchObject({ name: 'Bangs_100.hair' });
    // As a worker crash at the last start left it: set aside whole (in the page: the strand file's bytes stay bytes).
    await page.evaluate(() => new Promise<void>((resolve, reject) => {
      const open = indexedDB.open('coif');
      open.onsuccess = () => {
        const tx = open.result.transaction('autosave', 'readwrite'), s = tx.objectStore('autosave');
        const style = s.get('style'), hair = s.get('hair');
        hair.onsuccess = () => {
          s.put({ key: 'unrestored:1-1', style: style.result.style, hair: hair.result, reason: 'the editor worker failed', savedAt: 1 }, 'unrestored:1-1');
          s.delete('style');
          s.delete('hair');
        };
        tx.oncomplete = () => resolve();
        tx.onerror = () => reject(tx.error);
      };
    }));
    await page.reload();
    await settle(page);
    const notice = notices(page, 'Saved work that could not be restored');
    await expect.poll(() => notice.count()).toBe(1);
    expect(await notice.locator('a[download="Bangs_100.hair"]').count()).toBe(1);
    await notice.locator('#unrestored-retry').click();
    await page.waitForFunction(() => window.coif.state().strands === 100, undefined, { timeout: 60_000 });
    await settle(page);
    await expect.poll(async () => ((await readStore(page)) as string[]).filter((k) => k.startsWith('unrestored:'))).toEqual([]);
    expect(await savedStyle(page)).toBe(style);
    expect(await readStore(page, 'hair')).toMatchObject({ name: 'Bangs_100.hair' });
    // And a reload brings it back from the slot.
    await reloadSaved(page);
    await settle(page);
    await expect.poll(() => notices(page, 'Your work is back').count()).toBe(1);
    expect((await state(page)).strands).toBe(100);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
    await page.close();
  });

  it('does not write over storage it could not read', { timeout: 180_000 }, async () => {
    const page = await app.open('?density=10');
    await settle(page);
    const style = await savedStyle(page);
    // The next start finds the database refusing reads (as a broken or over-quota store does).
    await page.addInitScript(() => {
      if (sessionStorage.getItem('refuseReads') !== '1') return;
      IDBObjectStore.prototype.get = () => { throw new DOMException('The database is broken.', 'UnknownError'); };
    });
    await page.evaluate(() => sessionStorage.setItem('refuseReads', '1'));
    await page.reload();
    await settle(page);
    await expect.poll(() => notices(page, 'could not be read').count()).toBe(1);
    expect((await state(page)).autosave.paused).toContain('The database is broken.');
    await setParams(page, { density: 12 });
    await settle(page);
    expect(await savedStyle(page)).toBe(style);
    // Readable again: the work is back.
    await page.evaluate(() => sessionStorage.removeItem('refuseReads'));
    await page.reload();
    await settle(page);
    await expect.poll(() => notices(page, 'Your work is back').count()).toBe(1);
    expect((await state(page)).params).toMatchObject({ density: 10 });
    await page.close();
  });

  it('reports every failed autosave, and clears the warning once a save succeeds', async () => {
    const page = await app.open(FRESH, undefined, () => {
      const put = IDBObjectStore.prototype.put;
      IDBObjectStore.prototype.put = function (this: IDBObjectStore, ...args: Parameters<IDBObjectStore['put']>) {
        if ((window as unknown as { refusePuts?: boolean }).refusePuts) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
        return put.apply(this, args);
      };
    });
    await settle(page);
    const refuse = (on: boolean) => page.evaluate((v) => { (window as unknown as { refusePuts: boolean }).refusePuts = v; }, on);
    const failed = notices(page, 'Autosave failed');

    await refuse(true);
    await setParams(page, { density: 10 });
    await settle(page);
    await expect.poll(() => failed.count()).toBe(1);
    expect(await failed.textContent()).toContain('The quota has been exceeded.');
    await setParams(page, { density: 12 });
    await settle(page);
    await expect.poll(async () => (await state(page)).autosave.failures).toBe(2);
    expect(await failed.count()).toBe(1);
    expect(await failed.textContent()).toContain('2 saves in a row');
    expect(await page.locator('#status-text').textContent()).toContain('autosave failing');

    await refuse(false);
    await setParams(page, { density: 14 });
    await settle(page);
    await expect.poll(() => failed.count()).toBe(0);
    expect(await notices(page, 'Autosave works again').count()).toBe(1);
    expect((await state(page)).autosave.failing).toBeNull();
    expect(JSON.parse((await savedStyle(page))!).params.density).toBe(14);

    // A failure after that is a new one: reported again.
    await refuse(true);
    await setParams(page, { density: 16 });
    await settle(page);
    await expect.poll(() => failed.count()).toBe(1);
    await page.close();
  });

  it('lets one tab autosave, tells the other, and hands the slot over on request', async () => {
    const first = await app.open(FRESH);
    await settle(first);
    await setParams(first, { density: 10 });
    await settle(first);
    const firstStyle = await savedStyle(first);
    const second = await app.open(FRESH, first);
    await settle(second);
    await expect.poll(() => notices(second, 'Coif is open in another tab').count()).toBe(1);
    expect((await state(second)).autosave.writer).toBe(false);
    expect(await second.locator('#status-text').textContent()).toContain('not autosaved (another tab)');
    // The second tab's work does not overwrite the first's.
    await setParams(second, { density: 12 });
    await settle(second);
    expect(await savedStyle(first)).toBe(firstStyle);

    await notices(second, 'Coif is open in another tab').locator('#autosave-here').click();
    await expect.poll(() => notices(first, 'Another tab autosaves now').count()).toBe(1);
    expect((await state(first)).autosave.writer).toBe(false);
    expect((await state(second)).autosave.writer).toBe(true);
    await expect.poll(async () => JSON.parse((await savedStyle(second))!).params.density).toBe(12);
    // The first tab now leaves the slot alone.
    await setParams(first, { density: 18 });
    await settle(first);
    expect(JSON.parse((await savedStyle(first))!).params.density).toBe(12);
    await second.close();
    await first.close();
  });

  it('asks before unsaved work is replaced, and not once it is saved', async () => {
    const page = await app.open(FRESH);
    await settle(page);
    expect((await state(page)).unsaved).toBe(false);
    await setParams(page, { density: 10 });
    await settle(page);
    expect((await state(page)).unsaved).toBe(true);
    const dialog = page.locator('#unsaved-dialog');
    const menu = async (value: string) => {
      await page.locator('#file-menu sl-button').click();
      await page.locator(`#file-menu sl-menu-item[value="${value}"]`).click();
    };

    // File → New, then Cancel: the work stays.
    await menu('new');
    await expect.poll(() => dialog.getAttribute('open')).toBe('');
    expect(await dialog.textContent()).toContain('not saved to a file');
    await page.locator('#unsaved-cancel').click();
    await settle(page);
    expect((await state(page)).params).toMatchObject({ density: 10 });
    // A dropped or opened style file asks too.
    await page.setInputFiles('#open-file', { name: 'other.coif.json', mimeType: 'application/json', buffer: Buffer.from((await page.evaluate(() => window.coif.document()))!.replace('"density": 10', '"density": 8')) });
    await expect.poll(() => dialog.getAttribute('open')).toBe('');
    await page.keyboard.press('Escape');
    await expect.poll(() => dialog.getAttribute('open')).toBeNull();
    await settle(page);
    expect((await state(page)).params).toMatchObject({ density: 10 });
    // Discard: the mannequin's fresh hair replaces it.
    await menu('mannequin');
    await page.locator('#unsaved-discard').click();
    await settle(page);
    expect((await state(page)).params).toMatchObject({ density: 10 });
    expect((await state(page)).unsaved).toBe(false);

    // Saved with Ctrl+S, nothing is asked.
    await setParams(page, { density: 16 });
    await settle(page);
    const download = page.waitForEvent('download');
    await page.keyboard.press('Control+s');
    await download;
    expect((await state(page)).unsaved).toBe(false);
    await menu('new');
    await settle(page);
    expect(await dialog.getAttribute('open')).toBeNull();
    // Unsaved work and a strand file: the import dialog says so itself.
    await setParams(page, { density: 18 });
    await settle(page);
    await page.setInputFiles('#hair-file', { name: 'x.hair', mimeType: 'application/octet-stream', buffer: Buffer.from('HAIR') });
    await expect.poll(() => page.locator('#import-unsaved').isVisible()).toBe(true);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
    await page.close();
  });

  it('shows a reference photo behind the head in its view only, and keeps it and its settings over a reload', { timeout: 240_000 }, async () => {
    mkdirSync('test-output', { recursive: true });
    // Few strands: each frame of the software GPU draws them all.
    const page = await app.open('?density=10');
    await settle(page);
    const photo = new PNG({ width: 48, height: 64 });
    for (let i = 0; i < photo.data.length; i += 4) photo.data.set([0, 255, 0, 255], i);
    const front = async () => {
      await page.evaluate(() => Promise.all([...document.querySelectorAll('sl-alert')].map((a) => (a as HTMLElement & { hide(): Promise<void> }).hide())));
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
      await page.keyboard.press('Numpad1');
    };
    /** The canvas, saved as `name`: its pixels of the photo's green, and whether the head's centre shows it. */
    const green = async (name: string) => {
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const shot = PNG.sync.read(await page.locator('#viewport canvas').screenshot({ path: `test-output/${name}.png` }));
      const box = (await page.locator('#viewport canvas').boundingBox())!;
      const [cx, cy] = await page.evaluate(() => window.coif.project(0, 2, 8));
      const isGreen = (i: number) => shot.data[i + 1] > shot.data[i] + 30 && shot.data[i + 1] > shot.data[i + 2] + 30;
      let n = 0, level = 0;
      for (let i = 0; i < shot.data.length; i += 4) if (isGreen(i)) { n++; level += shot.data[i + 1]; }
      const centre = (Math.round(cy - box.y) * shot.width + Math.round(cx - box.x)) * 4;
      return { n, level: n ? level / n : 0, centre: isGreen(centre) };
    };
    const refs = async () => JSON.parse((await page.evaluate(() => window.coif.document()))!).references;

    await front();
    // A file that is no image is refused by name, and nothing changes.
    await page.setInputFiles('#reference-file', { name: 'notes.png', mimeType: 'image/png', buffer: Buffer.from('not a picture') });
    await expect.poll(() => notices(page, 'could not be loaded').first().textContent(), { timeout: 60_000 }).toContain('notes.png is not a PNG, JPEG or WebP image');
    expect(await refs()).toBeUndefined();
    await page.setInputFiles('#reference-file', { name: 'front.png', mimeType: 'image/png', buffer: PNG.sync.write(photo) });
    await expect.poll(() => page.textContent('#reference-status'), { timeout: 60_000 }).toContain('front.png, 48 × 64 pixels');
    expect(await refs()).toEqual([{ view: 'front', file: 'front.png', opacity: 0.6, scale: 32, offset: [0, 0], visible: true }]);
    // 32 cm high: around the head, which covers it.
    const shown = await green('reference-front');
    expect(shown.n).toBeGreaterThan(5000);
    expect(shown.centre).toBe(false);
    await page.keyboard.press('Numpad3');
    expect((await green('reference-side')).n).toBe(0);

    // Opacity near its low end: fainter, and the document has it.
    await front();
    const range = page.locator('#reference-opacity');
    await range.scrollIntoViewIfNeeded();
    const box = (await range.boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.25, box.y + box.height / 2);
    await expect.poll(async () => (await refs())[0].opacity, { timeout: 60_000 }).toBeLessThan(0.35);
    const opacity = (await refs())[0].opacity;
    await front();
    const faint = await green('reference-faint');
    expect(faint.level).toBeLessThan(shown.level - 30);

    // Back after a reload: the photo, its settings, and where it shows.
    await reloadSaved(page);
    await settle(page);
    await expect.poll(() => page.textContent('#reference-status'), { timeout: 60_000 }).toContain('front.png, 48 × 64 pixels');
    expect((await refs())[0]).toMatchObject({ file: 'front.png', opacity });
    await front();
    const restored = await green('reference-restored');
    expect(restored.n).toBeGreaterThan(5000);
    expect(Math.abs(restored.level - faint.level)).toBeLessThan(10);
    await page.screenshot({ path: 'test-output/reference-panel.png' });

    // A style that names a photo not at hand opens, says so, and keeps its settings; the photo at hand stays.
    const doc = JSON.parse((await page.evaluate(() => window.coif.document()))!);
    doc.references.push({ view: 'side', file: 'gone.jpg', opacity: 0.5, scale: 30, offset: [1, 2], visible: true });
    await page.evaluate((t) => window.coif.loadStyle('with-side.coif.json', t), JSON.stringify(doc));
    await settle(page);
    await expect.poll(() => notices(page, 'not at hand').first().textContent(), { timeout: 60_000 }).toContain('gone.jpg (side)');
    expect(await refs()).toEqual(doc.references);
    await front();
    expect((await green('reference-opened')).n).toBeGreaterThan(5000);
    expect((page as Page & { errors: string[] }).errors).toEqual([]);
    await page.close();
  });
});
