// Serves the built page (build-web/site) on http://127.0.0.1:PORT/ with the headers that
// make it cross-origin isolated (COOP and COEP), so that the browser's clock, and with
// it the page's plan times, is fine-grained (5 us instead of 100 us):
//   node web/serve.mjs [PORT] [DIR]
// `python3 -m http.server` in the folder serves the same page with the coarse clock.
import {siteDir, startServer} from './harness.mjs';

const port = Number(process.argv[2] || 8000);
const server = await startServer(process.argv[3] || siteDir, {isolated: true, port});
console.log(`serving ${process.argv[3] || siteDir} at ${server.url} (Ctrl-C stops)`);
