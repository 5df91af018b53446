// Every section of the app's messages, registered once. Import this module
// (for its effect) before calling t(): web/main.ts and the tests do.
import { register } from './index.js';
import common from './messages/common.js';
import background from './messages/background.js';
import photoCheck from './messages/photo-check.js';
import guide from './messages/guide.js';
import install from './messages/install.js';
import page from './messages/page.js';
import build from './messages/build.js';
import form from './messages/form.js';
import photos from './messages/photos.js';
import results from './messages/results.js';
import camera from './messages/camera.js';
import inspector from './messages/inspector.js';
import rigs from './messages/rigs.js';
import cases from './messages/cases.js';
import core from './messages/core.js';
import errors from './messages/errors.js';
import compare from './messages/compare.js';

for (const section of [common, page, build, form, photos, results, camera, inspector, background, rigs, cases, core, errors, photoCheck, guide, install, compare]) register(section);
