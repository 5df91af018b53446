// Two builds from one config:
//   vite build                -> dist/ (hosted: files, manifest, service worker)
//   vite build --mode single  -> dist/tomolimb.html (one self-contained file:
//                                script, style, worker and .wasm inlined)
import { defineConfig, type Plugin } from 'vite';
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import installWords from './web/i18n/messages/install.js';

const root = dirname(fileURLToPath(import.meta.url));
const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
// The core's two builds (SIMD and plain; web/core/simd.ts chooses).
const wasmFiles = { simd: join(root, 'wasm-core/pkg/tomolimb_bindings_bg.wasm'), plain: join(root, 'wasm-core/pkg/tomolimb_bindings_plain_bg.wasm') };

const HOSTED_CSP = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "img-src 'self' blob: data:",
  "worker-src 'self'",
  "connect-src 'self'",
  "manifest-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

const singleCsp = (scriptHash: string, styleHash: string) =>
  [
    "default-src 'none'",
    `script-src '${scriptHash}' 'wasm-unsafe-eval'`,
    `style-src '${styleHash}'`,
    'img-src blob: data:',
    // The worker runs from a blob: URL made from its inlined source.
    'worker-src blob:',
    "connect-src 'none'",
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'none'",
  ].join('; ');

const sha256 = (s: string) => `sha256-${createHash('sha256').update(s, 'utf8').digest('base64')}`;

function walk(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? walk(p) : [p];
  });
}

/** Both builds of the .wasm as base64 for the one-file edition (only the chosen one is decoded). */
function wasmBase64(): Plugin {
  const b64 = (f: string) => JSON.stringify(readFileSync(f).toString('base64'));
  return {
    name: 'tomolimb-wasm-base64',
    resolveId: (id) => (id === 'virtual:wasm-base64' ? '\0wasm-base64' : null),
    load: (id) => (id === '\0wasm-base64' ? `export const simd = ${b64(wasmFiles.simd)};\nexport const plain = ${b64(wasmFiles.plain)};` : null),
  };
}

/**
 * The web app manifest in each language: its name and description from the
 * install section of the message catalogue (manifest.webmanifest in English,
 * manifest.<lang>.webmanifest for the others; the page points its link at
 * the one for the language shown, so the browser's install dialog speaks it).
 */
function writeManifests(outDir: string) {
  const base = JSON.parse(readFileSync(join(outDir, 'manifest.webmanifest'), 'utf8'));
  for (const [lang, words] of Object.entries(installWords)) {
    const m = { ...base, lang, name: words['install.manifest_name'], description: words['install.manifest_description'] };
    const file = lang === 'en' ? 'manifest.webmanifest' : `manifest.${lang}.webmanifest`;
    writeFileSync(join(outDir, file), JSON.stringify(m, null, 2) + '\n');
  }
}

/** The hosted edition: CSP meta, and sw.js listing every file with a content version. */
function hosted(): Plugin {
  let outDir = '';
  return {
    name: 'tomolimb-hosted',
    apply: 'build',
    configResolved(c) {
      outDir = resolve(c.root, c.build.outDir);
    },
    transformIndexHtml: (html) => html.replace('<meta charset="utf-8" />', `<meta charset="utf-8" />\n    <meta http-equiv="Content-Security-Policy" content="${HOSTED_CSP}" />`),
    closeBundle() {
      writeManifests(outDir);
      const files = walk(outDir)
        .map((p) => relative(outDir, p).split('\\').join('/'))
        .filter((f) => f !== 'sw.js' && f !== 'tomolimb.html' && !f.endsWith('.map'))
        .sort();
      const h = createHash('sha256');
      for (const f of files) h.update(f).update(readFileSync(join(outDir, f)));
      const version = h.digest('hex').slice(0, 12);
      const list = ['./', ...files.map((f) => `./${f}`)];
      const sw = readFileSync(join(root, 'web/sw.js'), 'utf8').replace('__VERSION__', version).replace('__FILES__', JSON.stringify(list, null, 2));
      writeFileSync(join(outDir, 'sw.js'), sw);
    },
  };
}

/** The one-file edition: inline the script and style, hash them into the CSP, write dist/tomolimb.html. */
function single(): Plugin {
  let outDir = '';
  return {
    name: 'tomolimb-single',
    apply: 'build',
    configResolved(c) {
      outDir = resolve(c.root, c.build.outDir);
    },
    transformIndexHtml: (html) => html.replace(/\s*<link[^>]*data-hosted-only[^>]*>/g, ''),
    closeBundle() {
      let html = readFileSync(join(outDir, 'index.html'), 'utf8');
      const read = (href: string) => readFileSync(join(outDir, href.replace(/^\.?\//, '')), 'utf8');
      let script = '';
      let style = '';
      html = html.replace(/<script type="module" crossorigin src="([^"]+)"><\/script>/, (_, src) => {
        script = read(src).replace(/<\/script/gi, '<\\/script');
        return '<!--script-->';
      });
      html = html.replace(/<link rel="stylesheet" crossorigin href="([^"]+)">/, (_, href) => {
        style = read(href);
        return '<!--style-->';
      });
      if (!script) throw new Error('single-file build: no entry script found in index.html');
      if (/<link rel="modulepreload"/.test(html)) throw new Error('single-file build: the script was split into chunks');
      html = html.replace('<!--style-->', () => `<style>${style}</style>`).replace('<!--script-->', () => `<script type="module">${script}</script>`);
      html = html.replace('<meta charset="utf-8" />', `<meta charset="utf-8" />\n    <meta http-equiv="Content-Security-Policy" content="${singleCsp(sha256(script), sha256(style))}" />`);
      mkdirSync(join(root, 'dist'), { recursive: true });
      writeFileSync(join(root, 'dist/tomolimb.html'), html);
      // The hosted app offers this file for a USB stick: precache it too, so
      // it can be saved offline (a new version of it is a new app version).
      const swPath = join(root, 'dist/sw.js');
      if (existsSync(swPath)) {
        const sw = readFileSync(swPath, 'utf8');
        if (!sw.includes('"./tomolimb.html"')) {
          const h = createHash('sha256').update(html).digest('hex').slice(0, 6);
          writeFileSync(swPath, sw.replace(/const VERSION = '([^']+)';/, `const VERSION = '$1-${h}';`).replace('const FILES = [', 'const FILES = [\n  "./tomolimb.html",'));
        }
      }
    },
  };
}

export default defineConfig(({ mode }) => {
  const isSingle = mode === 'single';
  return {
    root,
    base: './',
    publicDir: isSingle ? false : 'web/public',
    define: { __APP_VERSION__: JSON.stringify(pkg.version) },
    resolve: {
      alias: [
        { find: /^node:(fs\/promises|url)$/, replacement: join(root, 'web/platform/node-stub.ts') },
        { find: 'virtual:platform', replacement: join(root, isSingle ? 'web/platform/single.ts' : 'web/platform/hosted.ts') },
      ],
    },
    worker: {
      format: isSingle ? 'iife' : 'es',
      rollupOptions: { output: { codeSplitting: false } },
    },
    build: {
      outDir: isSingle ? 'build/single' : 'dist',
      emptyOutDir: true,
      target: 'es2022',
      sourcemap: false,
      chunkSizeWarningLimit: 4000,
      // Hosted: the .wasm stays a file (precached); one-file: it is inlined by wasmBase64.
      assetsInlineLimit: isSingle ? (f: string) => !f.endsWith('.wasm') : 4096,
      modulePreload: { polyfill: false },
      rollupOptions: isSingle ? { output: { codeSplitting: false } } : {},
    },
    server: { host: '127.0.0.1' },
    preview: { host: '127.0.0.1' },
    plugins: [wasmBase64(), isSingle ? single() : hosted()],
  };
});
