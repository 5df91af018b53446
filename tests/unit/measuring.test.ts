import { describe, expect, it } from 'vitest';
import { MEASURING_KEYS, withMeasuring } from '../../web/app/measuring.js';
import { SETTING_KINDS } from '../../web/core/types.js';

describe('measuring again', () => {
  it('takes the form\'s measuring settings over the build\'s, and keeps the rest of the build\'s', () => {
    const built = { distance_mm: 750, camera_height_mm: 120, levels_mm: [20, 40], side: 'left' as const };
    const form = { distance_mm: 800, reference_mm: 310, distal_end: 'top' };
    expect(withMeasuring(built, form)).toEqual({ distance_mm: 750, camera_height_mm: 120, reference_mm: 310, distal_end: 'top' });
  });
  it('names only settings the core has', () => {
    for (const k of MEASURING_KEYS) expect(SETTING_KINDS).toHaveProperty(k);
  });
});
