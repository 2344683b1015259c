/** A regrowth worker thread (core/regrowth-pool.ts) in Node. */
import { parentPort } from 'node:worker_threads';
import { serveRegrowth } from '../core/regrowth-pool.ts';

parentPort!.on('message', serveRegrowth);
parentPort!.postMessage('ready');
