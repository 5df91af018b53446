// What was dropped on the page: plain files, or folders walked to the files
// inside them (with their paths, so photos sort by folder, then name).
export interface Picked {
  name: string;
  /** Path inside a dropped folder, or the name. */
  path: string;
  file: File;
}

/** The parts of the File and Directory Entries API the walk uses (tests give fakes). */
export interface EntryLike {
  isFile: boolean;
  isDirectory: boolean;
  name: string;
  file?(ok: (f: File) => void, fail: (e: unknown) => void): void;
  createReader?(): { readEntries(ok: (batch: EntryLike[]) => void, fail: (e: unknown) => void): void };
}

/** Every file under the entries, depth first, in the order the browser lists them. */
export async function walkEntries(entries: EntryLike[]): Promise<Picked[]> {
  const out: Picked[] = [];
  const walk = async (entry: EntryLike, prefix: string): Promise<void> => {
    if (entry.isFile && entry.file) {
      const f = await new Promise<File>((res, rej) => entry.file!(res, rej));
      out.push({ name: f.name, path: prefix + f.name, file: f });
    } else if (entry.isDirectory && entry.createReader) {
      const reader = entry.createReader();
      // readEntries gives a batch at a time (100 in Chromium) until an empty one.
      for (;;) {
        const batch = await new Promise<EntryLike[]>((res, rej) => reader.readEntries(res, rej));
        if (!batch.length) break;
        for (const e of batch) await walk(e, `${prefix}${entry.name}/`);
      }
    }
  };
  for (const e of entries) await walk(e, '');
  return out;
}

/** The files of a drop; folders only when the browser gives entries for every item. */
export async function filesFromDrop(dt: DataTransfer): Promise<Picked[]> {
  const entries = [...dt.items].filter((i) => i.kind === 'file').map((i) => (i.webkitGetAsEntry?.() ?? null) as EntryLike | null);
  if (!entries.length || entries.some((e) => !e)) return [...dt.files].map((f) => ({ name: f.name, path: f.name, file: f }));
  return walkEntries(entries as EntryLike[]);
}
