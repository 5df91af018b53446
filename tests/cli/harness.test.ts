// The test harness cannot pass by accident: the browser tests fail, not
// skip, when Chromium is missing and CI=true (as CI runs them).
import { describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { root } from './helpers.js';

describe('browser test runner', () => {
  it('fails under CI=true when Chromium is missing, and says so', () => {
    const run = (ci: string) => spawnSync(process.execPath, [join(root, 'tests/e2e/run.mjs')], { encoding: 'utf8', env: { ...process.env, CI: ci, CHROMIUM: join(root, 'no-such-chromium') } });
    const ci = run('true');
    expect(ci.status).toBe(1);
    expect(ci.stdout).toMatch(/no-such-chromium is missing/);
    expect(ci.stdout).toMatch(/^0 passed, 1 failed$/m);
    const local = run('');
    expect(local.status).toBe(0);
    expect(local.stdout).toMatch(/skipped/);
  });
});
