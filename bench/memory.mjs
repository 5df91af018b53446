// Peak memory of the browser a benchmark drives, read from /proc (Linux):
// every process descended from this one is found anew at each sample (a
// renderer or worker process may start at any time), and its proportional
// set size (PSS: shared pages divided among the processes sharing them, so
// the processes' figures add up) read from /proc/PID/smaps_rollup. Chromium's
// renderer processes (--type=renderer) hold the page and its dedicated
// workers, which are threads of the renderer.
import { readFileSync, readdirSync } from 'node:fs';

function children() {
  const parent = new Map();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      // The parent pid is the fourth field, after the command in parentheses.
      const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
      parent.set(Number(d), Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]));
    } catch {
      // The process ended while being listed.
    }
  }
  return parent;
}

function descendants(root) {
  const parent = children();
  const out = [];
  const seen = new Set([root]);
  let grew = true;
  while (grew) {
    grew = false;
    for (const [pid, ppid] of parent) {
      if (!seen.has(pid) && seen.has(ppid)) {
        seen.add(pid);
        out.push(pid);
        grew = true;
      }
    }
  }
  return out;
}

const kb = (text, field) => Number(new RegExp(`^${field}:\\s+(\\d+) kB`, 'm').exec(text)?.[1] ?? 0);

/** One reading, MB: PSS and RSS of the renderers, PSS of every descendant. */
function sample(root) {
  const m = { renderer: 0, rendererRss: 0, all: 0 };
  for (const pid of descendants(root)) {
    try {
      const rollup = readFileSync(`/proc/${pid}/smaps_rollup`, 'utf8');
      const pss = kb(rollup, 'Pss') / 1024;
      m.all += pss;
      if (readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes('--type=renderer')) {
        m.renderer += pss;
        m.rendererRss += kb(rollup, 'Rss') / 1024;
      }
    } catch {
      // Ended between the listing and the reading.
    }
  }
  return m;
}

/** Samples every `ms` until stopped; `peak()` is the largest of each figure since `reset()`. */
export function memorySampler(root, ms = 100) {
  let peak = { renderer: 0, rendererRss: 0, all: 0 };
  const take = () => {
    const m = sample(root);
    for (const k of Object.keys(peak)) peak[k] = Math.max(peak[k], m[k]);
    return m;
  };
  const timer = setInterval(take, ms);
  return {
    now: async () => take(),
    peak: () => {
      take();
      return { ...peak };
    },
    reset: () => {
      peak = { renderer: 0, rendererRss: 0, all: 0 };
    },
    stop: () => clearInterval(timer),
  };
}
