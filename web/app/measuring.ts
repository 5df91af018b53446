// Measuring the built model again: which settings only measure it (a
// change to them measures the kept model again, without building it again),
// and the build's settings with the form's measuring ones in their place.
import type { Settings, SettingKey } from '../core/types.js';

/** The settings that only measure the model (the core's `Measuring`). */
export const MEASURING_KEYS: SettingKey[] = ['levels_mm', 'reference_mm', 'reference_name', 'level_step_mm', 'distal_end', 'side', 'aop_spokes', 'aop_slice_mm'];

/** The build's settings with the form's measuring settings in place of its own (one cleared in the form is cleared). */
export function withMeasuring(built: Settings, form: Settings): Settings {
  const out: Record<string, unknown> = { ...built };
  for (const k of MEASURING_KEYS) {
    if (form[k] === undefined) delete out[k];
    else out[k] = form[k];
  }
  return out as Settings;
}
