// Every section of the app's messages, registered once. Import this module
// (for its effect) before calling t(): web/main.ts and the tests do.
import { register } from './index.js';
import common from './messages/common.js';
import photoCheck from './messages/photo-check.js';
import guide from './messages/guide.js';
import install from './messages/install.js';

for (const section of [common, photoCheck, guide, install]) register(section);
