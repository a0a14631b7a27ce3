// A mesh read back from a file, welded and handed to Manifold (manifold-3d,
// the solid-mesh library of OpenSCAD and Blender): a closed surface has to
// come back as a valid solid of the volume swept printed.

import Module from 'manifold-3d';

let manifoldModule = null;

async function manifold() {
  if (!manifoldModule) {
    manifoldModule = await Module();
    manifoldModule.setup();
  }
  return manifoldModule;
}

// The corners of a mesh record, three vertex indices per triangle.
export function cornersOf(record) {
  if (record.index) return record.index;
  const count = record.position.length / 3;
  const corners = new Uint32Array(count);
  for (let i = 0; i < count; ++i) corners[i] = i;
  return corners;
}

// The vertices the corners use, merged where their positions are equal as
// 32-bit floats (0 and -0 are equal; the files hold floats, or decimals of
// them): the welded positions and the triangles over them. An
// open-addressing hash table on the coordinates' bits keeps this fast on
// the larger models.
export function weld(position, corners) {
  const count = position.length / 3;
  const bits = new Uint32Array(Float32Array.from(position, (v) => (v === 0 ? 0 : v)).buffer);
  const size = 2 ** Math.ceil(Math.log2(2 * Math.min(count, corners.length) + 2));
  const table = new Int32Array(size).fill(-1);
  const remap = new Int32Array(count).fill(-1);
  const welded = [];
  const triVerts = new Uint32Array(corners.length);
  for (let k = 0; k < corners.length; ++k) {
    const i = corners[k];
    if (remap[i] < 0) {
      const x = bits[3 * i], y = bits[3 * i + 1], z = bits[3 * i + 2];
      let slot = (Math.imul(x, 0x9e3779b1) ^ Math.imul(y, 0x85ebca77) ^ Math.imul(z, 0xc2b2ae3d)) & (size - 1);
      for (;;) {
        const j = table[slot];
        if (j < 0) {
          table[slot] = i;
          remap[i] = welded.length / 3;
          welded.push(position[3 * i], position[3 * i + 1], position[3 * i + 2]);
          break;
        }
        if (bits[3 * j] === x && bits[3 * j + 1] === y && bits[3 * j + 2] === z) {
          remap[i] = remap[j];
          break;
        }
        slot = (slot + 1) & (size - 1);
      }
    }
    triVerts[k] = remap[i];
  }
  return { positions: Float64Array.from(welded), triVerts };
}

// Signed volume (divergence theorem, in double) and area of triangles, and
// the sum of their perimeters (which bounds how much the area changes when
// the vertices move a little).
export function volumeAndArea(positions, triVerts) {
  let volume = 0;
  let area = 0;
  let perimeters = 0;
  for (let t = 0; t < triVerts.length; t += 3) {
    const a = 3 * triVerts[t], b = 3 * triVerts[t + 1], c = 3 * triVerts[t + 2];
    const ax = positions[a], ay = positions[a + 1], az = positions[a + 2];
    const ux = positions[b] - ax, uy = positions[b + 1] - ay, uz = positions[b + 2] - az;
    const vx = positions[c] - ax, vy = positions[c + 1] - ay, vz = positions[c + 2] - az;
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    volume += (ax * nx + ay * ny + az * nz) / 6;
    area += Math.hypot(nx, ny, nz) / 2;
    perimeters += Math.hypot(ux, uy, uz) + Math.hypot(vx, vy, vz) + Math.hypot(ux - vx, uy - vy, uz - vz);
  }
  return { volume, area, perimeters };
}

// Manifold's verdict on welded triangles: its status, and its volume and
// counts when it accepted them.
export async function solidOf(positions, triVerts) {
  const { Manifold, Mesh } = await manifold();
  const mesh = new Mesh({ numProp: 3, vertProperties: Float32Array.from(positions), triVerts });
  let solid;
  try {
    solid = new Manifold(mesh);
  } catch (error) {
    return { status: error.code ?? String(error.message ?? error) };
  }
  try {
    return { status: solid.status(), volume: solid.volume(), vertices: solid.numVert(), triangles: solid.numTri(),
      genus: solid.genus() };
  } finally {
    solid.delete();
  }
}
