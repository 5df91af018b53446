// Settings given as JSON files on the command line (`--rig room2.json`):
// read, checked by the core on their own, and any problem told in one
// sentence naming the file (main.ts puts the flag and the file in front).
import { readFile } from 'node:fs/promises';
import { TomolimbError } from '../web/core/errors.js';
import { checkRig, parseRigText } from '../web/core/rig.js';
import type { Settings, SettingKey } from '../web/core/types.js';

/** Why a file cannot be read, in plain words. */
function unreadable(e: NodeJS.ErrnoException): string {
  if (e.code === 'ENOENT') return 'no such file';
  if (e.code === 'EISDIR') return 'is a folder, not a file';
  if (e.code === 'EACCES' || e.code === 'EPERM') return 'cannot be read (permission denied)';
  return `cannot be read (${e.message})`;
}

/** The settings the files hold, by key; a `usage` TomolimbError about that key otherwise. */
export async function readSettingFiles(files: Partial<Record<SettingKey, string>>, check: (s: Settings) => void): Promise<Settings> {
  const out: Settings = {};
  for (const [key, path] of Object.entries(files) as [SettingKey, string][]) {
    // The rig is the one object setting; another would need its own reader.
    if (key !== 'rig') throw new TomolimbError('internal', `no reader for a ${key} file`);
    let text: string;
    try {
      text = await readFile(path, 'utf8');
    } catch (e) {
      throw new TomolimbError('usage', unreadable(e as NodeJS.ErrnoException), { setting: key });
    }
    try {
      const rig = parseRigText(text);
      checkRig(rig, check);
      out.rig = rig;
    } catch (e) {
      if (e instanceof TomolimbError && e.kind === 'usage') throw new TomolimbError('usage', e.problem, { setting: key });
      throw e;
    }
  }
  return out;
}
