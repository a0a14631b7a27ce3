// Each format read back with the loader three.js ships for it (the loaders
// of three/examples/jsm that web viewers use), and the result flattened to
// one plain record per mesh the loader made:
//
//   { name, position: Float32Array, index: Uint32Array | null,
//     attributes: { position, normal, uv, ...: { array, itemSize } } }
//
// Anything a loader prints with console.warn or console.error while it
// reads a file is kept as a complaint: three's loaders report malformed
// input that way and go on. Each loader is imported when its format is
// read (this runs once a test).

import { readFileSync } from 'node:fs';

// A loader's run with its console complaints caught.
async function withComplaints(run) {
  const complaints = [];
  const saved = { warn: console.warn, error: console.error };
  console.warn = (...args) => complaints.push(`warning: ${args.join(' ')}`);
  console.error = (...args) => complaints.push(`error: ${args.join(' ')}`);
  try {
    const result = await run();
    return { result, complaints };
  } finally {
    console.warn = saved.warn;
    console.error = saved.error;
  }
}

function arrayBufferOf(bytes) {
  return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
}

// One record of a BufferGeometry: every attribute de-interleaved into a
// plain array.
function recordOf(name, geometry) {
  const attributes = {};
  for (const [key, attribute] of Object.entries(geometry.attributes)) {
    if (!attribute.isInterleavedBufferAttribute && !attribute.normalized) {
      attributes[key] = { array: attribute.array, itemSize: attribute.itemSize };
      continue;
    }
    const array = new Float64Array(attribute.count * attribute.itemSize);
    for (let i = 0; i < attribute.count; ++i) {
      for (let c = 0; c < attribute.itemSize; ++c) {
        array[i * attribute.itemSize + c] = attribute.getComponent(i, c);
      }
    }
    attributes[key] = { array, itemSize: attribute.itemSize };
  }
  const index = geometry.index ? Uint32Array.from(geometry.index.array) : null;
  return { name, position: attributes.position?.array ?? new Float64Array(0), index, attributes };
}

// The meshes of an object tree in traversal order, named after the nearest
// named object (three names a glTF primitive's mesh after its node).
function meshesOf(root) {
  const records = [];
  root.traverse((object) => {
    if (!object.isMesh) return;
    let named = object;
    while (named && !named.name) named = named.parent;
    const record = recordOf(named ? named.name : '', object.geometry);
    // three's DoubleSide (2): both faces drawn, as glTF's doubleSided asks.
    record.doubleSided = object.material?.side === 2;
    records.push(record);
  });
  return records;
}

async function loadObj(bytes) {
  const { OBJLoader } = await import('three/examples/jsm/loaders/OBJLoader.js');
  const text = new TextDecoder().decode(bytes);
  const group = new OBJLoader().parse(text);
  return meshesOf(group);
}

// Binary STL is one soup of triangles; an ASCII STL's solids come back as
// the geometry's groups, with their names in userData.groupNames.
async function loadStl(bytes) {
  const { STLLoader } = await import('three/examples/jsm/loaders/STLLoader.js');
  const geometry = new STLLoader().parse(arrayBufferOf(bytes));
  const whole = recordOf('', geometry);
  const names = geometry.userData.groupNames;
  if (!names || geometry.groups.length === 0) return [whole];
  return geometry.groups.map((group, i) => sliceRecord(whole, names[i].trim(), group.start, group.count));
}

// The corners [start, start + count) of a non-indexed record.
function sliceRecord(record, name, start, count) {
  const attributes = {};
  for (const [key, { array, itemSize }] of Object.entries(record.attributes)) {
    attributes[key] = { array: array.slice(start * itemSize, (start + count) * itemSize), itemSize };
  }
  return { name, position: attributes.position.array, index: null, attributes };
}

async function loadPly(bytes) {
  const { PLYLoader } = await import('three/examples/jsm/loaders/PLYLoader.js');
  const geometry = new PLYLoader().parse(arrayBufferOf(bytes));
  return [recordOf('', geometry)];
}

// GLTFLoader in node: parse() on the file's bytes (a .gltf as its JSON
// text), so nothing is fetched but the data: URIs of its buffers, which
// node's fetch reads. three's FileLoader reports progress with the
// browser's ProgressEvent, which node lacks: a plain Event of that name
// stands in.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, { lengthComputable = false, loaded = 0, total = 0 } = {}) {
    super(type);
    Object.assign(this, { lengthComputable, loaded, total });
  }
};
async function loadGltf(bytes, format) {
  const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
  const loader = new GLTFLoader();
  const data = format === 'gltf' ? new TextDecoder().decode(bytes) : arrayBufferOf(bytes);
  return new Promise((resolve, reject) => {
    loader.parse(data, '', (gltf) => resolve(meshesOf(gltf.scene)), (error) => reject(error));
  });
}

// The meshes of FILE as three.js loads it, and what the loader complained of.
export async function loadMeshes(format, file) {
  const bytes = readFileSync(file);
  const loaders = { obj: loadObj, stl: loadStl, ply: loadPly, glb: loadGltf, gltf: loadGltf };
  const loader = loaders[format];
  if (!loader) throw new Error(`no three.js loader for format ${format}`);
  const { result, complaints } = await withComplaints(() => loader(bytes, format));
  return { meshes: result, complaints, bytes };
}
