#!/usr/bin/env node
// check.mjs checked: files of every format made from one OBJ that swept
// wrote (three.js's exporters for binary STL, PLY and glTF; a few lines
// here for ASCII STL with one solid per surface and for 3MF), which must
// pass, and the same files broken in the ways a writer breaks them, which
// each must fail with the matching message. So the checks of a format are
// known to work before the CLI writes it, and known to catch what they
// claim to catch.
//
//   node self_test.mjs SWEPT MODEL.swp
//
// MODEL should have open and closed surfaces (examples/curve-kinds.swp).

import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Scene, Mesh, BufferGeometry, MeshStandardMaterial, DoubleSide, FrontSide } from 'three';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { STLExporter } from 'three/examples/jsm/exporters/STLExporter.js';
import { PLYExporter } from 'three/examples/jsm/exporters/PLYExporter.js';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { mergeVertices } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { zipSync, strToU8 } from 'three/examples/jsm/libs/fflate.module.js';
import { checkFile } from './check.mjs';
import { parseSummary, withExactNumbers } from './summary.mjs';

// GLTFExporter reads its Blobs back with the browser's FileReader.
globalThis.FileReader ??= class {
  readAsArrayBuffer(blob) {
    blob.arrayBuffer().then((buffer) => {
      this.result = buffer;
      this.onloadend?.();
    });
  }
  readAsDataURL(blob) {
    blob.arrayBuffer().then((buffer) => {
      this.result = `data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(buffer).toString('base64')}`;
      this.onloadend?.();
    });
  }
};

if (process.argv.length !== 4) {
  console.error('usage: node self_test.mjs SWEPT MODEL.swp');
  process.exit(2);
}
const [swept, model] = process.argv.slice(2);
const dir = mkdtempSync(join(tmpdir(), 'swept-interop-self-test.'));
process.on('exit', () => rmSync(dir, { recursive: true, force: true }));

const objFile = join(dir, 'model.obj');
// The report's surfaces, with -v's volumes and areas to every digit.
const built = spawnSync(swept, ['build', model, '-o', objFile, '-v'], { encoding: 'utf8' });
if (built.status !== 0) throw new Error(`swept build ${model} failed: ${built.stderr}`);
const surfaces = withExactNumbers(parseSummary(built.stdout), built.stderr);
if (!surfaces.some((s) => s.closed && s.volumeText.length > 12)) throw new Error('swept build -v printed no volume to every digit');
if (!surfaces.some((s) => s.closed) || !surfaces.some((s) => !s.closed) || surfaces.length < 2) {
  console.error(`self_test.mjs: ${model} should have two or more surfaces, open and closed ones`);
  process.exit(2);
}

// The OBJ's meshes as three.js loads them, welded where position, normal
// and uv agree (how PLY and glTF keep them), in a scene; open surfaces
// double-sided.
function sceneOf(openSide) {
  const scene = new Scene();
  new OBJLoader().parse(readFileSync(objFile, 'utf8')).children.forEach((loaded, k) => {
    const side = surfaces[k].closed ? FrontSide : openSide;
    const mesh = new Mesh(mergeVertices(loaded.geometry), new MeshStandardMaterial({ side }));
    mesh.name = loaded.name;
    scene.add(mesh);
  });
  return scene;
}
const scene = sceneOf(DoubleSide);
const meshes = scene.children;

function asciiStl() {
  let text = '';
  for (const mesh of meshes) {
    const p = mesh.geometry.attributes.position;
    const index = mesh.geometry.index.array;
    text += `solid ${mesh.name}\n`;
    for (let t = 0; t < index.length; t += 3) {
      const [a, b, c] = [index[t], index[t + 1], index[t + 2]].map((i) => [p.getX(i), p.getY(i), p.getZ(i)]);
      const u = a.map((x, k) => b[k] - x), v = a.map((x, k) => c[k] - x);
      const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      const length = Math.hypot(...n) || 1;
      text += ` facet normal ${n.map((x) => x / length).join(' ')}\n  outer loop\n`;
      for (const corner of [a, b, c]) text += `   vertex ${corner.join(' ')}\n`;
      text += '  endloop\n endfacet\n';
    }
    text += `endsolid ${mesh.name}\n`;
  }
  return text;
}

// A 3MF package of the welded positions (3MF keeps no normals), a model
// object for each closed surface and a surface object for each open one;
// coordinates with `decimals` fixed decimals, or all of a double's.
function threeMf({ modelXml = undefined, contentTypes = true, unit = 'millimeter', decimals = undefined, openType = 'surface' } = {}) {
  const text = (x) => (decimals === undefined ? String(x) : x.toFixed(decimals));
  let objects = '';
  let items = '';
  meshes.forEach((mesh, k) => {
    const welded = mergeVertices(new BufferGeometry().setAttribute('position', mesh.geometry.attributes.position)
      .setIndex(mesh.geometry.index));
    const p = welded.attributes.position;
    const index = welded.index.array;
    let vertices = '';
    for (let i = 0; i < p.count; ++i) vertices += `<vertex x="${text(p.getX(i))}" y="${text(p.getY(i))}" z="${text(p.getZ(i))}"/>`;
    let triangles = '';
    for (let t = 0; t < index.length; t += 3) triangles += `<triangle v1="${index[t]}" v2="${index[t + 1]}" v3="${index[t + 2]}"/>`;
    const type = surfaces[k].closed ? 'model' : openType;
    objects += `<object id="${k + 1}" type="${type}" name="${mesh.name}"><mesh><vertices>${vertices}</vertices>` +
      `<triangles>${triangles}</triangles></mesh></object>`;
    items += `<item objectid="${k + 1}"/>`;
  });
  const xml = modelXml ?? `<?xml version="1.0" encoding="UTF-8"?>\n<model unit="${unit}" xml:lang="en-US" ` +
    `xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"><resources>${objects}</resources>` +
    `<build>${items}</build></model>\n`;
  const parts = {
    '_rels/.rels': strToU8('<?xml version="1.0" encoding="UTF-8"?>\n<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">' +
      '<Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>\n'),
    '3D/3dmodel.model': strToU8(xml),
  };
  if (contentTypes) {
    parts['[Content_Types].xml'] = strToU8('<?xml version="1.0" encoding="UTF-8"?>\n<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">' +
      '<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>' +
      '<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>\n');
  }
  return { xml, bytes: zipSync(parts) };
}

function write(name, data) {
  const file = join(dir, name);
  writeFileSync(file, typeof data === 'string' ? data : new Uint8Array(data.buffer ?? data, data.byteOffset ?? 0, data.byteLength));
  return file;
}

const stlBinary = new STLExporter().parse(scene, { binary: true });
const plyOf = (options) => new PLYExporter().parse(scene, null, options);
const plyBinary = await plyOf({ binary: true, littleEndian: true });
const plyAscii = await plyOf({ binary: false });
const glb = await new GLTFExporter().parseAsync(scene, { binary: true });
const gltf = JSON.stringify(await new GLTFExporter().parseAsync(scene, { binary: false }));
const package3mf = threeMf();

// Byte surgery on copies.
function withBytes(data, change) {
  const bytes = new Uint8Array(data.buffer ? data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength) : data.slice(0));
  change(new DataView(bytes.buffer), bytes);
  return bytes;
}
const flippedObj = (() => {
  // The first closed surface's triangles wound the other way round.
  const closed = surfaces.find((s) => s.closed).name;
  let inside = false;
  return readFileSync(objFile, 'utf8').split('\n').map((line) => {
    if (line.startsWith('o ')) inside = line.slice(2).trim() === closed;
    if (!inside || !line.startsWith('f ')) return line;
    const [, a, b, c] = line.split(/\s+/);
    return `f ${a} ${c} ${b}`;
  }).join('\n');
})();
const nanObj = readFileSync(objFile, 'utf8').replace(/^v (\S+)/m, 'v nan');
const wrongVolume = surfaces.map((s) => (s.closed ? { ...s, volume: s.volume * 1.01, volumeText: String(s.volume * 1.01) } : s));
// 3e-6 off: inside the 6 digits the report rounds to, outside the 1e-6
// that the volume to every digit must be met within.
const nearVolume = surfaces.map((s) => (s.closed ? { ...s, volume: s.volume * (1 + 3e-6), volumeText: String(s.volume * (1 + 3e-6)) } : s));
const wrongTriangles = surfaces.map((s, i) => (i === 0 ? { ...s, triangles: s.triangles + 1 } : s));
const firstGlbFloat = (() => {
  // The first vertex's x in the binary chunk, made NaN.
  const view = new DataView(glb);
  const jsonLength = view.getUint32(12, true);
  return 20 + jsonLength + 8;
})();
const glbJson = JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, new DataView(glb).getUint32(12, true))));
const positionView = glbJson.bufferViews[glbJson.accessors[glbJson.meshes[0].primitives[0].attributes.POSITION].bufferView];
const nanGlb = withBytes(glb, (view) => view.setFloat32(firstGlbFloat + (positionView.byteOffset ?? 0), NaN, true));
const cases = [
  // [title, format, file, options, undefined (must pass) or the failure to expect]
  ['OBJ as swept writes it', 'obj', objFile, {}],
  ['binary STL, three.js STLExporter', 'stl', write('b.stl', stlBinary), { up: 'y' }],
  ['ASCII STL, one solid per surface', 'stl', write('a.stl', asciiStl()), { ascii: true, up: 'y' }],
  ['binary PLY, three.js PLYExporter', 'ply', write('b.ply', plyBinary), { up: 'y' }],
  ['ASCII PLY, three.js PLYExporter', 'ply', write('a.ply', plyAscii), { ascii: true, up: 'y' }],
  ['GLB, three.js GLTFExporter', 'glb', write('m.glb', glb), {}],
  ['glTF with a data: URI, three.js GLTFExporter', 'gltf', write('m.gltf', gltf), {}],
  ['3MF', '3mf', write('m.3mf', package3mf.bytes), { up: 'y' }],
  ['3MF with 6 fixed decimals', '3mf', write('m6.3mf', threeMf({ decimals: 6 }).bytes), { up: 'y' }],

  ['a closed surface wound inward', 'obj', write('flipped.obj', flippedObj), {}, /not positive: the triangles wind inward/],
  ['a NaN coordinate', 'obj', write('nan.obj', nanObj), {}, /NaN or infinite/],
  ['another volume printed', 'obj', objFile, { surfaces: wrongVolume }, /Manifold's volume .*, want .*swept printed/],
  ['a volume 3e-6 off, to every digit', 'obj', objFile, { surfaces: nearVolume }, /Manifold's volume .*, want .*swept printed/],
  ['another triangle count printed', 'obj', objFile, { surfaces: wrongTriangles }, /triangles, want/],
  ['a y-up STL where z-up is the default', 'stl', write('b.stl', stlBinary), {}, /it is the reference's box as drawn/],
  ['a binary STL whose header starts with "solid"', 'stl',
    write('solid.stl', withBytes(stlBinary, (view, bytes) => bytes.set(strToU8('solid swept'), 0))), { up: 'y' },
    /header starts with "solid"/],
  ['a binary STL one triangle short', 'stl',
    write('short.stl', withBytes(stlBinary, (view) => view.setUint32(80, view.getUint32(80, true) + 1, true))), { up: 'y' },
    /header counts triangles/],
  ['ASCII asked for, binary written', 'stl', write('b.stl', stlBinary), { ascii: true, up: 'y' }, /not text starting with "solid"/],
  ['a PLY whose comments misplace a surface', 'ply',
    write('comments.ply', plyAscii.replace('format ascii 1.0\n', `format ascii 1.0\ncomment surface ${surfaces[0].name}: faces 0 to 4\n`)),
    { ascii: true, up: 'y' }, /PLY header comments say/],
  ['a big-endian PLY', 'ply', write('be.ply', await plyOf({ binary: true, littleEndian: false })), { up: 'y' },
    /binary_big_endian 1.0", want "format binary_little_endian 1.0"/],
  ['a GLB whose open surfaces are single-sided', 'glb',
    write('single.glb', await new GLTFExporter().parseAsync(sceneOf(FrontSide), { binary: true })), {},
    /an open surface whose material is not doubleSided/],
  ['a GLB with a NaN position', 'glb', write('nan.glb', nanGlb), {}, /glTF-Validator error ACCESSOR_INVALID_FLOAT/],
  ['a 3MF without [Content_Types].xml', '3mf', write('nct.3mf', threeMf({ contentTypes: false }).bytes), { up: 'y' },
    /no part \[Content_Types\]\.xml/],
  ['a 3MF triangle past the vertices', '3mf',
    write('range.3mf', threeMf({ modelXml: package3mf.xml.replace(/v1="\d+"/, 'v1="999999"') }).bytes), { up: 'y' },
    /triangles index no vertex/],
  // Volume and area allow for the file's decimals; the bounding box does not.
  ['a 3MF with 3 fixed decimals', '3mf', write('m3.3mf', threeMf({ decimals: 3 }).bytes), { up: 'y' },
    /^bounding box .*, want/],
  ['a 3MF whose open surface is a model', '3mf', write('open.3mf', threeMf({ openType: 'model' }).bytes), { up: 'y' },
    /an open surface of 3MF type model/],
  ['a 3MF of another unit', '3mf', write('unit.3mf', threeMf({ unit: 'furlong' }).bytes), { up: 'y' }, /is none of micron/],
  ['a 3MF that is not well-formed', '3mf',
    write('xml.3mf', threeMf({ modelXml: package3mf.xml.replace('</resources>', '</resource>') }).bytes), { up: 'y' },
    /not well-formed XML/],
  ['OBJ text named .stl', 'stl', objFile, {}, /the file is OBJ text, not stl/],
];

let failed = 0;
for (const [title, format, file, options, expected] of cases) {
  const report = await checkFile({ format, file, surfaces, reference: objFile, ...options });
  const failures = report.failures.join('\n');
  const ok = expected ? expected.test(failures) : report.failures.length === 0;
  if (!ok) ++failed;
  const outcome = expected ? `caught: ${report.failures.find((f) => expected.test(f)) ?? '(not caught)'}` : 'passes';
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${title}: ${outcome}`);
  if (!ok) for (const line of [...report.notes, ...report.failures]) console.log(`       ${line}`);
}
console.log(`self_test.mjs: ${cases.length - failed} of ${cases.length} cases as expected`);
process.exit(failed ? 1 : 0);
