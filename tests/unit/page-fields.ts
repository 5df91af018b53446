// The calibration form's setting fields as index.html declares them: id,
// core setting (data-setting), and a select's choices.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { FieldSpec, FormValues } from '../../web/app/calibration.js';
import type { SettingKey } from '../../web/core/types.js';

export const html = readFileSync(join(import.meta.dirname, '../../index.html'), 'utf8');

export const PAGE_FIELDS: FieldSpec[] = [...html.matchAll(/<(input|select) id="(\w+)"([^>]*)>/g)]
  .map((m) => {
    const key = m[3].match(/data-setting="(\w+)"/)?.[1] as SettingKey | undefined;
    const body = m[1] === 'select' ? html.slice(m.index! + m[0].length, html.indexOf('</select>', m.index)) : '';
    const choices = m[1] === 'select' ? [...body.matchAll(/<option value="([^"]*)"/g)].map((o) => o[1]) : undefined;
    return { id: m[2], key, label: m[2], choices };
  })
  .filter((f) => f.key);

/** The form as it starts: empty fields, each select on its first choice. */
export const PAGE_DEFAULTS: FormValues = Object.fromEntries(PAGE_FIELDS.map((f) => [f.id, f.choices?.[0] ?? '']));
