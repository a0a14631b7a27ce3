#!/usr/bin/env node
// One model in every format, in one process (run_model.sh): for each
// FORMAT, swept writes the model into a fresh folder of a temporary one,
// check.mjs checks the file against what swept printed, and the outcome
// goes to RESULTS/FORMAT.log and RESULTS/FORMAT.status (0 passed, 77
// skipped, 1 failed). The reference OBJ of the bounding boxes is written
// once for all formats.
//
//   node run_model.mjs SWEPT MODEL RESULTS FORMAT...
//
// MODEL is a .swp file or demo (what `swept demo` writes); FORMAT is obj,
// stl, ply, glb, gltf, 3mf, or stl-ascii or ply-ascii (with --ascii).

import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { checkFile, reportLines } from './check.mjs';
import { parseSummary, withExactNumbers } from './summary.mjs';

if (process.argv.length < 6) {
  console.error('usage: node run_model.mjs SWEPT MODEL RESULTS FORMAT...');
  process.exit(2);
}
const [swept, model, results, ...specs] = process.argv.slice(2);
const demo = model === 'demo';
rmSync(results, { recursive: true, force: true });
mkdirSync(results, { recursive: true });
const scratch = mkdtempSync(join(tmpdir(), 'swept-interop.'));
process.on('exit', () => rmSync(scratch, { recursive: true, force: true }));

function run(args, log) {
  log.push(`interop: ${[swept, ...args].join(' ')}`);
  const result = spawnSync(swept, args, { encoding: 'utf8', maxBuffer: 1 << 26 });
  if (result.error) throw result.error;
  return result;
}

// Whether the model has nothing to write (swept check finds no surface).
let nothingToWrite;
function hasNoSurface() {
  if (nothingToWrite === undefined) {
    const check = spawnSync(swept, ['check', model], { encoding: 'utf8' });
    nothingToWrite = check.status === 0 && !/ triangles, /.test(check.stdout);
  }
  return nothingToWrite;
}

let reference;
function referenceObj(log) {
  if (reference === undefined) {
    const file = join(scratch, 'reference.obj');
    const written = run(['build', '-q', model, '-o', file], log);
    if (written.status !== 0) throw new Error(`the reference OBJ failed: ${written.stderr}`);
    reference = file;
  }
  return reference;
}

async function checkOne(spec, log) {
  const format = spec.replace(/-ascii$/, '');
  const ascii = format !== spec;
  const dir = join(scratch, spec);
  mkdirSync(dir);
  try {
    const written = demo ? join(dir, `swept-demo.${format}`) : join(dir, `model.${format}`);
    const args = demo
      ? ['demo', '-o', dir, '--no-png', '-v', ...(format === 'obj' ? [] : ['--format', format])]
      : ['build', model, '-o', written, '-v'];
    if (ascii) args.push('--ascii');
    const build = run(args, log);
    const lines = (text) => (text.trim() ? text.trimEnd().split('\n') : []);
    log.push(...lines(build.stdout));
    if (build.status !== 0) {
      if (!demo && hasNoSurface()) {
        log.push(`interop: skipped: ${basename(model)} has no named surface to write`);
        return 77;
      }
      log.push(...lines(build.stderr), `interop: swept failed to write ${spec} (exit status ${build.status})`);
      return 1;
    }
    if (!existsSync(written)) {
      log.push(`interop: swept wrote no ${written} (it wrote: ${readdirSync(dir).join(', ')})`);
      return 1;
    }
    // The report's lines, with -v's volumes and areas to every digit.
    const surfaces = withExactNumbers(parseSummary(build.stdout), build.stderr);
    if (surfaces.length === 0) {
      log.push('interop: swept printed no surface lines to check the file against');
      return 1;
    }
    const report = await checkFile({
      format, file: written, surfaces, ascii, reference: format === 'obj' || demo ? undefined : referenceObj(log),
    });
    log.push(...reportLines(report, `${spec} of ${basename(model)}`, surfaces.length));
    return report.failures.length ? 1 : 0;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

for (const spec of specs) {
  const log = [];
  let status;
  try {
    status = await checkOne(spec, log);
  } catch (error) {
    log.push(`run_model.mjs: ${error.stack ?? error}`);
    status = 1;
  }
  writeFileSync(join(results, `${spec}.log`), `${log.join('\n')}\n`);
  writeFileSync(join(results, `${spec}.status`), `${status}\n`);
  console.log(`${basename(model)} ${spec}: ${status === 0 ? 'passed' : status === 77 ? 'skipped' : 'FAILED'}`);
}
