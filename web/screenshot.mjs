// Pictures of the page for docs/web.md, taken in Debian's Chromium:
//   node web/screenshot.mjs [OUT_DIR]     (default docs/img; needs scripts/build-web.sh)
// web-demo.png: paper-indoor-1 in auto mode (legs, lambda colours, model);
// web-paper.png: paper-three-circles in paper mode (the repulsion signs).
import path from 'node:path';

import {launchBrowser, openPage, repoRoot, siteDir, startServer} from './harness.mjs';

const outDir = path.resolve(process.argv[2] || path.join(repoRoot, 'docs/img'));
const server = await startServer(siteDir, {isolated: true});  // fine-grained times
const browser = await launchBrowser();
try {
  const page = await openPage(browser.context, server.url + '?map=paper-indoor-1.json');
  await page.click('#bench');  // the timing row, as a user sees it after "Time it"
  await page.screenshot({path: path.join(outDir, 'web-demo.png')});
  await page.selectOption('#map-select', 'paper-three-circles.json');
  await page.waitForFunction(() => window.homotopathPage.state.name === 'maps/paper-three-circles.json');
  await page.selectOption('#mode-select', 'paper');
  await page.screenshot({path: path.join(outDir, 'web-paper.png')});
  if (page.problems.length) throw new Error(page.problems.join('\n'));
  console.log(`wrote ${path.join(outDir, 'web-demo.png')} and web-paper.png`);
} finally {
  await browser.close();
  await server.close();
}
