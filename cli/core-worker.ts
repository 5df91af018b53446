// A core worker thread for the command line: its own instance of the core
// (the .wasm beside this bundle), serving the same operations as the app's
// workers; photos are read from disk here, so the main thread never holds
// their bytes.
import { parentPort } from 'node:worker_threads';
import { loadWasm } from '../web/core/wasm.js';
import { serveCore } from '../web/core/serve.js';
import { portEndpoint } from './node-worker.js';

if (parentPort) serveCore(portEndpoint(parentPort), () => loadWasm());
