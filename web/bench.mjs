// The page's plan time against the native one, in one command, on every shipped map:
//   node web/bench.mjs [--calls N] [--warm N] [--rounds R] [--cli-runs K] [--site DIR]
//                      [--native PATH] [--json OUT] [--check RATIO]
// Per map and round, alternately: the native hp_plan() (homotopath-web-native, the page's
// API compiled for the host, built by scripts/test-web.sh) and the page in Chromium
// (served cross-origin isolated, so that performance.now() is fine-grained) each make
// WARM untimed calls and CALLS timed ones of one plan each; the CLI (`homotopath plan`,
// one plan per process) runs K times. Printed: medians of PlanStats::time_ms (the
// planner's own clock, the same code in both) and of whole calls, the page's first plan
// after load, and the ratio page / native. --check RATIO exits 1 when a map's warm plan
// ratio exceeds RATIO.
import {spawnSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

import {cliPath, launchBrowser, nativePlan, openPage, repoRoot, shippedMaps, siteDir as defaultSite, startServer} from './harness.mjs';

const options = {calls: 50, warm: 500, rounds: 8, cliRuns: 16, site: defaultSite,
  native: path.join(repoRoot, 'build-web/homotopath-web-native'), json: '', check: 0};
for (let i = 2; i < process.argv.length; i += 2) {
  const key = process.argv[i].replace(/^--/, '').replace(/-(.)/g, (_, c) => c.toUpperCase());
  if (!(key in options)) {
    console.error(`bench: unknown option ${process.argv[i]}`);
    process.exit(2);
  }
  options[key] = typeof options[key] === 'number' ? Number(process.argv[i + 1]) : process.argv[i + 1];
}

const median = (list) => {
  const s = list.filter(Number.isFinite).sort((a, b) => a - b);
  const n = s.length;
  return n === 0 ? NaN : n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
};
const f = (x, d = 3) => (Number.isFinite(x) ? x.toFixed(d) : '–');

function nativeRun(mapFile) {
  const run = spawnSync(options.native, [mapFile, String(options.calls), String(options.warm)],
    {encoding: 'utf8', maxBuffer: 64 << 20});
  if (run.status !== 0) throw new Error(`${options.native}: ${run.stderr}`);
  return JSON.parse(run.stdout);
}

const server = await startServer(options.site, {isolated: true});
const browser = await launchBrowser();
const rows = [];
let failed = false;
try {
  for (const file of shippedMaps()) {
    const mapFile = path.join(repoRoot, 'maps', file);
    const sample = {nativePlan: [], nativeCall: [], pagePlan: [], pageCall: [], cli: [], firstPlan: [], firstCall: []};
    for (let round = 0; round < options.rounds; ++round) {
      const native = nativeRun(mapFile);
      sample.nativePlan.push(...native.plan_ms);
      sample.nativeCall.push(...native.call_ms);

      // A fresh page each round: its first plan is planned by code not yet optimised.
      const page = await openPage(browser.context, `${server.url}?map=${encodeURIComponent(file)}`);
      const startup = await page.evaluate(() => window.homotopathPage.state.startup);
      sample.firstPlan.push(startup.firstPlanOwnMs);
      sample.firstCall.push(startup.firstCallMs);
      const b = await page.evaluate(([calls, warm]) => window.homotopathPage.benchmark(calls, warm), [options.calls, options.warm]);
      if (!b.ok) throw new Error(`${file}: ${b.error}`);
      if (!b.isolated) throw new Error('the page is not cross-origin isolated: its clock is coarse');
      sample.pagePlan.push(...b.plan_ms);
      sample.pageCall.push(...b.call_ms);
      await page.close();

      for (let k = 0; k < Math.ceil(options.cliRuns / options.rounds); ++k) {
        const cli = nativePlan(mapFile);
        sample.cli.push(cli.result.stats.time_ms);
      }
    }
    const row = {
      map: file.replace(/\.json$/, ''),
      native_plan_ms: median(sample.nativePlan), page_plan_ms: median(sample.pagePlan),
      native_call_ms: median(sample.nativeCall), page_call_ms: median(sample.pageCall),
      cli_plan_ms: median(sample.cli), page_first_plan_ms: median(sample.firstPlan),
      page_first_call_ms: median(sample.firstCall),
    };
    row.plan_ratio = row.page_plan_ms / row.native_plan_ms;
    row.call_ratio = row.page_call_ms / row.native_call_ms;
    rows.push(row);
    if (options.check > 0 && !(row.plan_ratio <= options.check)) failed = true;
  }
} finally {
  await browser.close();
  await server.close();
}

const version = spawnSync('/usr/bin/chromium', ['--version'], {encoding: 'utf8'}).stdout.trim();
console.log(`${options.rounds} rounds x ${options.calls} timed calls after ${options.warm} warm-up calls per map; ` +
  `CLI: ${options.cliRuns} processes per map (${path.relative(repoRoot, cliPath)}); ${version}`);
console.log('');
console.log('| map | native plan ms | page plan ms | ratio | native call ms | page call ms | ratio | CLI plan ms (cold process) | page first plan ms (after load) |');
console.log('|---|---:|---:|---:|---:|---:|---:|---:|---:|');
for (const r of rows) {
  console.log(`| ${r.map} | ${f(r.native_plan_ms)} | ${f(r.page_plan_ms)} | ${f(r.plan_ratio, 2)} | ${f(r.native_call_ms)} | ${f(r.page_call_ms)} | ${f(r.call_ratio, 2)} | ${f(r.cli_plan_ms)} | ${f(r.page_first_plan_ms)} |`);
}
if (options.json) fs.writeFileSync(options.json, JSON.stringify(rows, null, 1) + '\n');
if (failed) {
  console.error(`bench: a warm plan in the page took more than ${options.check} x the native time`);
  process.exit(1);
}
