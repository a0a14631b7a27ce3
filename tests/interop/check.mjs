#!/usr/bin/env node
// Checks one mesh file that swept wrote, read back with the programs users
// load such files in, against what swept printed when it wrote it.
//
//   node check.mjs FORMAT FILE --summary PRINTED.txt [--ascii] [--reference REF.obj]
//                  [--up y|z] [--drawn-up y|z] [--scale S] [--unit U]
//   node check.mjs FORMAT FILE --expect NAME:TRIANGLES:VERTICES:closed:VOLUME ...
//
// FORMAT is obj, stl, ply, glb, gltf or 3mf. PRINTED.txt holds what
// `swept build` (or check, or demo) printed: one line per surface with its
// vertex and triangle counts, closed or open, its volume and area.
//
// For every surface it checks that the file holds it as one mesh (or, in
// the single-mesh formats binary STL and PLY, as the next run of
// triangles), with the printed number of triangles; the vertices as the
// format keeps them (OBJ and 3MF: the welded ones; STL: three a triangle;
// PLY and glTF: at least the welded ones, split where a corner's normal or
// uv differs), and merging equal positions gives back the printed count;
// no NaN or infinity in any attribute; unit normals; the printed area; and
// for a closed surface, that Manifold (manifold-3d) accepts the welded
// mesh as a solid of the printed volume, outward (positive volume). glTF
// files also go through the Khronos glTF-Validator (no errors, no
// warnings), 3MF packages through the core specification's layout
// (threemf.mjs). With --reference, an OBJ of the same model written as
// drawn, the bounding boxes have to agree (turned z-up for STL and 3MF,
// which swept writes z-up, or as --up says; from z-up where --drawn-up z
// says the model is drawn so). --scale S says the file was
// written with --scale S: swept prints the model's own volume and area, so
// the file's are S^3 and S^2 times those, its box S times the reference's.
// --unit U (swept's --unit: micron, mm, cm, inch, foot, m) is the unit a
// 3MF has to say it is in; millimeter without it.
//
// Prints what it found and exits 1 if any check failed, 2 on bad usage.

import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { parseSummary, parseExpectation, printedRounding } from './summary.mjs';
import { loadMeshes } from './load.mjs';
import { cornersOf, weld, volumeAndArea, solidOf } from './solid.mjs';

const kFormats = ['obj', 'stl', 'ply', 'glb', 'gltf', '3mf'];
const kUpByDefault = { stl: 'z', '3mf': 'z' };
const kUnitNormalTolerance = 1e-5;
const kRelativeTolerance = 1e-6;
// swept's --unit names and the 3MF unit each stands for.
const k3mfUnits = { micron: 'micron', mm: 'millimeter', cm: 'centimeter', inch: 'inch', foot: 'foot', m: 'meter' };

function usage(message) {
  console.error(`check.mjs: ${message}`);
  console.error('usage: node check.mjs FORMAT FILE (--summary PRINTED.txt | --expect NAME:TRIANGLES:VERTICES:closed:VOLUME ...)');
  console.error('         [--ascii] [--reference REF.obj] [--up y|z] [--drawn-up y|z] [--scale S] [--unit U]');
  process.exit(2);
}

class Report {
  failures = [];
  notes = [];
  fail(message) {
    this.failures.push(message);
  }
  note(message) {
    this.notes.push(message);
  }
}

// ---- What the format itself says, before any loader.

function objObjects(text) {
  const objects = [];
  let current = null;
  let hasNormals = false;
  for (const line of text.split('\n')) {
    if (line.startsWith('o ')) {
      current = { name: line.slice(2).trim(), vertices: 0 };
      objects.push(current);
    } else if (line.startsWith('v ')) {
      if (!current) {
        current = { name: '', vertices: 0 };
        objects.push(current);
      }
      ++current.vertices;
    } else if (line.startsWith('vn ')) {
      hasNormals = true;
    }
  }
  return { objects, hasNormals };
}

function stlLayout(bytes, wantAscii, report) {
  const headerText = new TextDecoder('latin1').decode(bytes.subarray(0, Math.min(bytes.length, 80)));
  const binarySize = bytes.length >= 84 ? 84 + 50 * new DataView(bytes.buffer, bytes.byteOffset).getUint32(80, true) : -1;
  const looksAscii = /^\s*solid\b/.test(headerText) && binarySize !== bytes.length;
  if (wantAscii) {
    if (!looksAscii) report.fail('asked for ASCII STL, but the file is not text starting with "solid"');
    const tail = new TextDecoder().decode(bytes.subarray(Math.max(0, bytes.length - 300)));
    if (!/endsolid[^\n]*\s*$/.test(tail)) report.fail('the ASCII STL does not end with an endsolid line');
  } else {
    if (binarySize !== bytes.length) {
      report.fail(`binary STL of ${bytes.length} bytes, but its header counts triangles for ${binarySize}`);
    }
    if (headerText.startsWith('solid')) {
      report.fail('the binary STL header starts with "solid": readers that sniff the first bytes take it for ASCII');
    }
  }
}

function plyHeader(bytes, wantAscii, report) {
  const headText = new TextDecoder('latin1').decode(bytes.subarray(0, Math.min(bytes.length, 4096)));
  const end = headText.indexOf('end_header');
  if (!headText.startsWith('ply\n') || end < 0) {
    report.fail('not a PLY file: no "ply" line, or no end_header in its first 4 KiB (lines must end in \\n)');
    return null;
  }
  const lines = headText.slice(0, end).split('\n');
  const format = lines.find((l) => l.startsWith('format '));
  const want = wantAscii ? 'format ascii 1.0' : 'format binary_little_endian 1.0';
  if (format?.trim() !== want) report.fail(`PLY header says "${format}", want "${want}"`);
  const elements = {};
  let element = null;
  for (const line of lines) {
    const words = line.trim().split(/\s+/);
    if (words[0] === 'element') {
      element = { count: Number(words[2]), properties: [] };
      elements[words[1]] = element;
    } else if (words[0] === 'property' && element) {
      element.properties.push(words.slice(1).join(' '));
    }
  }
  if (!elements.vertex || !elements.face) report.fail('the PLY header lacks element vertex or element face');
  // swept's comments that say which faces are which surface, if any.
  elements.surfaces = lines.map((l) => /^comment surface (.*): faces (\d+) to (\d+)\s*$/.exec(l)).filter(Boolean)
    .map((m) => ({ name: m[1], start: Number(m[2]), end: Number(m[3]) }));
  return elements;
}

// What the first bytes say the file is, if they say it clearly.
function sniff(bytes) {
  const head = new TextDecoder('latin1').decode(bytes.subarray(0, 256));
  if (head.startsWith('glTF')) return 'glb';
  if (head.startsWith('PK\x03\x04')) return '3mf';
  if (head.startsWith('ply\n') || head.startsWith('ply\r')) return 'ply';
  if (/^\s*\{/.test(head)) return 'gltf';
  if (/^\s*solid\b/.test(head) && /\bfacet\b|\bendsolid\b/.test(head)) return 'stl';
  if (/^(#[^\n]*\n|\s*\n)*(o|v|vn|vt|g|mtllib) /.test(head)) return 'obj';
  return undefined;
}

// ---- Which mesh holds which surface.

// The corners [start, start + count) of a record as a record of their own
// (indexed ones keep the whole vertex arrays).
function cornerSlice(record, name, start, count) {
  if (record.index) return { ...record, name, index: record.index.subarray(start, start + count) };
  const attributes = {};
  for (const [key, { array, itemSize }] of Object.entries(record.attributes)) {
    attributes[key] = { array: array.subarray(start * itemSize, (start + count) * itemSize), itemSize };
  }
  return { name, position: attributes.position.array, index: null, attributes };
}

async function assignMeshes(format, meshes, surfaces, report) {
  const named = format === 'obj' || format === 'glb' || format === 'gltf' || format === '3mf' ||
    (format === 'stl' && (meshes.length > 1 || Boolean(meshes[0]?.name)));
  if (named) {
    if (meshes.length !== surfaces.length) {
      report.fail(`the file holds ${meshes.length} meshes (${meshes.map((m) => `'${m.name}'`).join(', ')}), ` +
        `swept printed ${surfaces.length} surfaces`);
    }
    // GLTFLoader names objects as three's animation bindings need them.
    const { PropertyBinding } = format === 'glb' || format === 'gltf' ? await import('three') : {};
    const nameOf = PropertyBinding ? (n) => PropertyBinding.sanitizeNodeName(n) : (n) => n;
    return surfaces.map((surface, i) => {
      const mesh = meshes[i];
      if (mesh && mesh.name !== nameOf(surface.name)) {
        report.fail(`mesh ${i} is named '${mesh.name}', want '${nameOf(surface.name)}'`);
      }
      return mesh;
    });
  }
  // One mesh for all surfaces: each surface is the next run of triangles.
  const whole = meshes[0];
  const corners = whole ? cornersOf(whole).length : 0;
  const expected = 3 * surfaces.reduce((sum, s) => sum + s.triangles, 0);
  if (meshes.length !== 1) report.fail(`the loader made ${meshes.length} meshes, want 1`);
  if (corners !== expected) {
    report.fail(`the file holds ${corners / 3} triangles, swept printed ${expected / 3} in all`);
    return surfaces.map(() => undefined);
  }
  let start = 0;
  return surfaces.map((surface) => {
    const slice = cornerSlice(whole, surface.name, start, 3 * surface.triangles);
    start += 3 * surface.triangles;
    return slice;
  });
}

// ---- Checks of one surface's mesh.

function checkFinite(mesh, where, report) {
  for (const [key, { array }] of Object.entries(mesh.attributes)) {
    let bad = 0;
    for (const value of array) if (!Number.isFinite(value)) ++bad;
    if (bad) report.fail(`${where}: ${bad} values of attribute ${key} are NaN or infinite`);
  }
}

function checkNormals(mesh, corners, where, report) {
  const normal = mesh.attributes.normal?.array;
  if (!normal) return;
  const used = new Set(corners);
  let notUnit = 0;
  let worst = 0;
  for (const i of used) {
    const length = Math.hypot(normal[3 * i], normal[3 * i + 1], normal[3 * i + 2]);
    const off = Math.abs(length - 1);
    if (!(off <= kUnitNormalTolerance)) ++notUnit;
    if (!(off <= worst)) worst = off;
  }
  if (notUnit) report.fail(`${where}: ${notUnit} of ${used.size} normals are not of unit length (|n| - 1 up to ${worst})`);

  // A normal on the far side of its triangle's winding shades the triangle
  // as seen from behind.
  const p = mesh.position;
  let against = 0;
  let trianglesAgainst = 0;
  for (let t = 0; t < corners.length; t += 3) {
    const [a, b, c] = [corners[t], corners[t + 1], corners[t + 2]];
    const ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
    const vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
    const fx = uy * vz - uz * vy, fy = uz * vx - ux * vz, fz = ux * vy - uy * vx;
    let cornersAgainst = 0;
    for (const i of [a, b, c]) {
      if (fx * normal[3 * i] + fy * normal[3 * i + 1] + fz * normal[3 * i + 2] < 0) ++cornersAgainst;
    }
    against += cornersAgainst;
    if (cornersAgainst === 3) ++trianglesAgainst;
  }
  if (trianglesAgainst) {
    report.fail(`${where}: ${trianglesAgainst} of ${corners.length / 3} triangles have all three normals against their winding`);
  }
  if (against) report.note(`${where}: ${against} of ${corners.length} corners have a normal against their triangle's winding`);
}

function checkIndices(mesh, where, report) {
  if (!mesh.index) return;
  const count = mesh.position.length / 3;
  let bad = 0;
  for (const i of mesh.index) if (!(i < count)) ++bad;
  if (bad) report.fail(`${where}: ${bad} indices point past the ${count} vertices`);
}

// |got - want| within the relative tolerance, the printing's rounding, or
// `slack`, what the file's own rounding of its coordinates allows.
function close(got, want, rounding, slack = 0) {
  const tolerance = Math.max(kRelativeTolerance * Math.abs(want), rounding * (1 + 1e-9), slack);
  return Math.abs(got - want) <= tolerance;
}

async function checkSurface(format, mesh, surface, layout, report) {
  const where = `'${surface.name}'`;
  if (!mesh) {
    report.fail(`${where}: no mesh in the file`);
    return null;
  }
  const corners = cornersOf(mesh);
  checkIndices(mesh, where, report);
  if (corners.length !== 3 * surface.triangles) {
    report.fail(`${where}: ${corners.length / 3} triangles, want ${surface.triangles}`);
  }
  checkFinite(mesh, where, report);
  checkNormals(mesh, corners, where, report);

  // The vertices as this format keeps them.
  let stored = mesh.index ? new Set(corners).size : corners.length;
  if (format === 'obj' && layout.obj) {
    // OBJLoader hands back three corners a triangle: count the file's v lines.
    const object = layout.obj.objects.find((o) => o.name === surface.name);
    if (object) stored = object.vertices;
    if (object && object.vertices !== surface.vertices) {
      report.fail(`${where}: ${object.vertices} v lines, want the ${surface.vertices} welded vertices`);
    }
  } else if (format === '3mf') {
    if (mesh.position.length / 3 !== surface.vertices) {
      report.fail(`${where}: ${mesh.position.length / 3} <vertex> elements, want the ${surface.vertices} welded vertices`);
    }
  } else if ((format === 'ply' || format === 'glb' || format === 'gltf') && stored < surface.vertices) {
    report.fail(`${where}: ${stored} vertices, fewer than the ${surface.vertices} welded ones`);
  }
  const { positions, triVerts } = weld(mesh.position, corners);
  const welded = positions.length / 3;
  if (welded !== surface.vertices) {
    report.fail(`${where}: ${welded} distinct positions, want the ${surface.vertices} welded vertices`);
  }
  const { volume, area, perimeters } = volumeAndArea(positions, triVerts);
  // Coordinates written to a grid of step q (3MF's fixed decimals) each move
  // up to q / 2, a vertex up to sqrt(3) q / 2: the area by up to half the
  // perimeters times that, the volume by up to the area times that.
  const shift = (Math.sqrt(3) / 2) * (layout.quantum ?? 0);
  const areaSlack = 0.5 * perimeters * shift;
  const volumeSlack = area * shift;
  if (!close(area, surface.area, surface.areaRounding, areaSlack) && surface.area !== undefined) {
    report.fail(`${where}: area ${area}, want ${surface.area} (swept printed ${surface.areaText})`);
  }
  let summary = `${where}: ${corners.length / 3} triangles, ${stored} vertices stored, ${welded} welded, area ${area.toPrecision(7)}`;
  if (format === 'glb' || format === 'gltf') {
    // A viewer culls back faces unless the material is double-sided: the
    // inside of an open surface would not show.
    if (!surface.closed && !mesh.doubleSided) report.fail(`${where}: an open surface whose material is not doubleSided`);
    summary += mesh.doubleSided ? ', double-sided' : ', single-sided';
  }
  if (format === '3mf') {
    // The core specification's object types: a closed surface is a model (a
    // part to print), an open one is not.
    if (surface.closed && mesh.type !== 'model') report.fail(`${where}: a closed surface of 3MF type ${mesh.type}, not model`);
    if (!surface.closed && (mesh.type === 'model' || mesh.type === 'solidsupport')) {
      report.fail(`${where}: an open surface of 3MF type ${mesh.type}, which is for closed solids`);
    }
    summary += `, type ${mesh.type}`;
  }
  if (surface.closed) {
    const solid = await solidOf(positions, triVerts);
    if (solid.status !== 'NoError') {
      report.fail(`${where}: Manifold refuses it as a solid: ${solid.status}`);
    } else {
      summary += `, Manifold: volume ${solid.volume.toPrecision(9)}, genus ${solid.genus}`;
      if (solid.volume <= 0) report.fail(`${where}: Manifold's volume ${solid.volume} is not positive: the triangles wind inward`);
      if (!close(Math.abs(solid.volume), surface.volume, surface.volumeRounding, volumeSlack)) {
        report.fail(`${where}: Manifold's volume ${solid.volume}, want ${surface.volume} (swept printed ${surface.volumeText})`);
      }
    }
    if (!close(volume, surface.volume, surface.volumeRounding, volumeSlack)) {
      report.fail(`${where}: the triangles' signed volume ${volume}, want ${surface.volume} (swept printed ${surface.volumeText})`);
    }
  } else {
    // An open surface has a boundary: Manifold must not take it for a solid.
    const solid = await solidOf(positions, triVerts);
    if (solid.status === 'NoError') {
      report.fail(`${where}: swept printed it open, but Manifold takes it for a closed solid of volume ${solid.volume}`);
    }
  }
  report.note(summary);
  return boundsOf(positions);
}

// ---- Bounding boxes against a reference OBJ.

function boundsOf(positions) {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let c = 0; c < 3; ++c) {
      min[c] = Math.min(min[c], positions[i + c]);
      max[c] = Math.max(max[c], positions[i + c]);
    }
  }
  return { min, max };
}

function union(boxes) {
  const all = boxes.filter(Boolean);
  return {
    min: [0, 1, 2].map((c) => Math.min(...all.map((b) => b.min[c]))),
    max: [0, 1, 2].map((c) => Math.max(...all.map((b) => b.max[c]))),
  };
}

function referenceBounds(file) {
  const positions = [];
  const pattern = /^v\s+(\S+)\s+(\S+)\s+(\S+)/gm;
  for (const m of readFileSync(file, 'utf8').matchAll(pattern)) positions.push(Number(m[1]), Number(m[2]), Number(m[3]));
  return boundsOf(positions);
}

// A box turned about x from one up axis to another: y-up to z-up takes
// (x, y, z) to (x, -z, y), z-up to y-up takes it to (x, z, -y).
function turned(box, from, to) {
  if (from === to) return box;
  if (to === 'z') return { min: [box.min[0], -box.max[2], box.min[1]], max: [box.max[0], -box.min[2], box.max[1]] };
  return { min: [box.min[0], box.min[2], -box.max[1]], max: [box.max[0], box.max[2], -box.min[1]] };
}

function boxesAgree(a, b) {
  const diagonal = Math.hypot(...[0, 1, 2].map((c) => a.max[c] - a.min[c]));
  const tolerance = 1e-5 * diagonal + 1e-6;
  return [0, 1, 2].every((c) => Math.abs(a.min[c] - b.min[c]) <= tolerance && Math.abs(a.max[c] - b.max[c]) <= tolerance);
}

function show(box) {
  const f = (v) => v.map((x) => x.toPrecision(6)).join(', ');
  return `(${f(box.min)}) to (${f(box.max)})`;
}

function scaled(box, scale) {
  return { min: box.min.map((v) => v * scale), max: box.max.map((v) => v * scale) };
}

function checkBounds(got, referenceFile, up, drawnUp, scale, report) {
  const reference = scaled(referenceBounds(referenceFile), scale);
  const want = turned(reference, drawnUp, up);
  const as = drawnUp === up ? `as drawn (${up}-up)` : `turned from ${drawnUp}-up to ${up}-up`;
  if (boxesAgree(got, want)) {
    report.note(`bounding box ${show(got)}: the reference's, ${as}`);
    return;
  }
  const other = drawnUp === up ? turned(reference, 'y', 'z') : reference;
  const hint = boxesAgree(got, other) ? ` (it is the reference's box ${drawnUp === up ? 'turned y-up to z-up' : 'as drawn'})` : '';
  report.fail(`bounding box ${show(got)}, want ${show(want)}, the reference's ${as}${hint}`);
}

// ---- The whole file.

// The expectations of a file written with --scale S, with the rounding of
// the printed volume and area scaled as they are.
function scaledSurface(surface, scale) {
  const times = (value, text, power) => (value === undefined ? {} : { value: value * scale ** power,
    rounding: printedRounding(text ?? String(value)) * scale ** power });
  const volume = times(surface.volume, surface.volumeText, 3);
  const area = times(surface.area, surface.areaText, 2);
  return { ...surface, volume: volume.value, volumeRounding: volume.rounding, area: area.value, areaRounding: area.rounding };
}

export async function checkFile({ format, file, surfaces: printed, ascii = false, reference, up, drawnUp = 'y', scale = 1, unit = 'mm' }) {
  const surfaces = printed.map((s) => scaledSurface(s, scale));
  const report = new Report();
  const layout = {};
  const kind = sniff(readFileSync(file));
  if (kind && kind !== format) {
    report.fail(`the file is ${kind === 'obj' ? 'OBJ text' : kind}, not ${format}`);
    return report;
  }
  let meshes;
  // Each format's extra readers are imported only where needed: this runs
  // once a test.
  if (format === '3mf') {
    const { load3mf } = await import('./threemf.mjs');
    const loaded = load3mf(file);
    loaded.problems.forEach((p) => report.fail(p));
    if (loaded.unit) report.note(`3MF unit: ${loaded.unit}; coordinates written to ${loaded.quantum}`);
    if (loaded.unit && loaded.unit !== k3mfUnits[unit]) report.fail(`3MF unit ${loaded.unit}, want ${k3mfUnits[unit]} (--unit ${unit})`);
    meshes = loaded.meshes;
    layout.quantum = loaded.quantum;
  } else {
    const bytes = readFileSync(file);
    if (format === 'obj') layout.obj = objObjects(bytes.toString('utf8'));
    if (format === 'stl') stlLayout(bytes, ascii, report);
    if (format === 'ply') layout.ply = plyHeader(bytes, ascii, report);
    if (format === 'glb' || format === 'gltf') {
      const { validateGltf } = await import('./gltf_validate.mjs');
      await validateGltf(bytes, format, file, report);
    }
    let loaded;
    try {
      loaded = await loadMeshes(format, file);
    } catch (error) {
      report.fail(`three.js's loader failed: ${error.stack ?? error}`);
      return report;
    }
    loaded.complaints.forEach((c) => report.fail(`three.js's loader: ${c}`));
    meshes = loaded.meshes;
    // OBJ without vn lines: three computes normals itself; judge only the file's.
    if (format === 'obj' && !layout.obj.hasNormals) meshes.forEach((m) => delete m.attributes.normal);
    if (format === 'ply' && layout.ply?.face) {
      const triangles = surfaces.reduce((sum, s) => sum + s.triangles, 0);
      if (layout.ply.face.count !== triangles) report.fail(`PLY header: element face ${layout.ply.face.count}, want ${triangles}`);
      // Where the header names each surface's faces, they are the next run
      // of the printed count.
      const named = layout.ply.surfaces;
      if (named.length) {
        let start = 0;
        const want = surfaces.map((s) => {
          const run = `${s.name}: faces ${start} to ${start + s.triangles}`;
          start += s.triangles;
          return run;
        });
        const got = named.map((n) => `${n.name}: faces ${n.start} to ${n.end}`);
        if (got.join('; ') !== want.join('; ')) report.fail(`PLY header comments say ${got.join('; ')}; want ${want.join('; ')}`);
      }
    }
  }
  const assigned = await assignMeshes(format, meshes, surfaces, report);
  const boxes = [];
  for (let i = 0; i < surfaces.length; ++i) boxes.push(await checkSurface(format, assigned[i], surfaces[i], layout, report));
  if (reference && boxes.some(Boolean)) checkBounds(union(boxes), reference, up ?? kUpByDefault[format] ?? 'y', drawnUp, scale, report);
  return report;
}

async function main() {
  let parsed;
  try {
    parsed = parseArgs({
      allowPositionals: true,
      options: {
        summary: { type: 'string' },
        expect: { type: 'string', multiple: true },
        ascii: { type: 'boolean' },
        reference: { type: 'string' },
        up: { type: 'string' },
        'drawn-up': { type: 'string' },
        scale: { type: 'string' },
        unit: { type: 'string' },
      },
    });
  } catch (error) {
    usage(error.message);
  }
  const { values, positionals } = parsed;
  if (positionals.length !== 2) usage('want FORMAT and FILE');
  const [format, file] = positionals;
  if (!kFormats.includes(format)) usage(`unknown format ${format} (want one of ${kFormats.join(', ')})`);
  if (values.up && values.up !== 'y' && values.up !== 'z') usage('--up is y or z');
  const drawnUp = values['drawn-up'] ?? 'y';
  if (drawnUp !== 'y' && drawnUp !== 'z') usage('--drawn-up is y or z');
  const scale = values.scale === undefined ? 1 : Number(values.scale);
  if (!(scale > 0)) usage('--scale is a number > 0');
  if (values.unit !== undefined && !k3mfUnits[values.unit]) usage(`--unit is one of ${Object.keys(k3mfUnits).join(', ')}`);
  const surfaces = [
    ...(values.summary ? parseSummary(readFileSync(values.summary, 'utf8')) : []),
    ...(values.expect ?? []).map(parseExpectation),
  ];
  if (surfaces.length === 0) usage('no surfaces to expect: give --summary with swept\'s printed lines, or --expect');

  const report = await checkFile({ format, file, surfaces, ascii: values.ascii, reference: values.reference, up: values.up,
    drawnUp, scale, unit: values.unit });
  for (const line of reportLines(report, `${format}${values.ascii ? ' (ASCII)' : ''} ${file}`, surfaces.length)) console.log(line);
  process.exit(report.failures.length ? 1 : 0);
}

// What a report says, as lines to print: notes, failures, a verdict.
export function reportLines(report, what, surfaceCount) {
  return [
    ...report.notes.map((note) => `  ${note}`),
    ...report.failures.map((failure) => `FAIL: ${failure}`),
    report.failures.length ? `check.mjs: ${what}: ${report.failures.length} checks failed`
      : `check.mjs: ${what}: ${surfaceCount} surfaces, all checks passed`,
  ];
}

if (import.meta.url === `file://${process.argv[1]}`) await main();
