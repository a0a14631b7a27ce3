// A 3MF package read the way the 3MF core specification lays it out: a zip
// (unpacked with fflate, the inflater three.js ships) holding
// [Content_Types].xml, _rels/.rels that points at the model part, and the
// model part 3D/3dmodel.model, XML in the core namespace with one
// <object> of <vertices> and <triangles> per mesh and a <build> of them.
// Returns the meshes as load.mjs records and a list of problems.

import { readFileSync } from 'node:fs';
import { unzipSync } from 'three/examples/jsm/libs/fflate.module.js';
import { XMLParser, XMLValidator } from 'fast-xml-parser';

const kCoreNamespace = 'http://schemas.microsoft.com/3dmanufacturing/core/2015/02';
const kModelRelationship = 'http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel';
const kModelContentType = 'application/vnd.ms-package.3dmanufacturing-3dmodel+xml';
const kRelsContentType = 'application/vnd.openxmlformats-package.relationships+xml';
const kUnits = ['micron', 'millimeter', 'centimeter', 'inch', 'foot', 'meter'];
const kModelPart = '3D/3dmodel.model';
const kObjectTypes = ['model', 'solidsupport', 'support', 'surface', 'other'];

// Elements that may repeat are always arrays, whatever their count.
const kRepeated = new Set(['Default', 'Override', 'Relationship', 'object', 'item']);

function parseXml(text, part, problems) {
  const verdict = XMLValidator.validate(text);
  if (verdict !== true) {
    problems.push(`${part} is not well-formed XML: ${verdict.err.msg} (line ${verdict.err.line})`);
    return null;
  }
  // A mesh's <vertices> and <triangles> stay text, read by elementsIn(): a
  // tree of objects for each of a large model's elements is slow to build.
  const parser = new XMLParser({
    ignoreAttributes: false,
    attributeNamePrefix: '',
    parseAttributeValue: false,
    isArray: (name) => kRepeated.has(name),
    stopNodes: ['*.vertices', '*.triangles'],
  });
  return parser.parse(text);
}

// The attributes of each <TAG .../> in the text of a well-formed element.
function elementsIn(text, tag) {
  const elements = [];
  if (typeof text !== 'string') return elements;
  for (const element of text.matchAll(new RegExp(`<${tag}\\b([^>]*?)/?>`, 'g'))) {
    const attributes = {};
    for (const a of element[1].matchAll(/([\w:.-]+)\s*=\s*(?:"([^"]*)"|'([^']*)')/g)) attributes[a[1]] = a[2] ?? a[3];
    elements.push(attributes);
  }
  return elements;
}

// A required non-negative integer attribute, or NaN.
function indexAttribute(element, name) {
  const text = element[name];
  return typeof text === 'string' && /^\d+$/.test(text) ? Number(text) : NaN;
}

function checkPackageParts(files, problems) {
  const decoder = new TextDecoder();
  for (const part of ['[Content_Types].xml', '_rels/.rels', kModelPart]) {
    if (!files[part]) problems.push(`the package has no part ${part} (it has: ${Object.keys(files).join(', ')})`);
  }
  if (files['[Content_Types].xml']) {
    const types = parseXml(decoder.decode(files['[Content_Types].xml']), '[Content_Types].xml', problems);
    const root = types?.Types;
    if (types && !root) problems.push('[Content_Types].xml has no <Types> root');
    if (root) {
      const defaults = root.Default ?? [];
      const overrides = root.Override ?? [];
      const typeOf = (extension, partName) =>
        overrides.find((o) => o.PartName === partName)?.ContentType ??
        defaults.find((d) => d.Extension?.toLowerCase() === extension)?.ContentType;
      if (typeOf('rels', '/_rels/.rels') !== kRelsContentType) {
        problems.push(`[Content_Types].xml gives .rels no content type ${kRelsContentType}`);
      }
      if (typeOf('model', `/${kModelPart}`) !== kModelContentType) {
        problems.push(`[Content_Types].xml gives /${kModelPart} no content type ${kModelContentType}`);
      }
    }
  }
  if (files['_rels/.rels']) {
    const rels = parseXml(decoder.decode(files['_rels/.rels']), '_rels/.rels', problems);
    const relationships = rels?.Relationships?.Relationship ?? [];
    const model = relationships.filter((r) => r.Type === kModelRelationship);
    if (rels && model.length !== 1) {
      problems.push(`_rels/.rels has ${model.length} relationships of type ${kModelRelationship}, not 1`);
    } else if (rels && model[0].Target !== `/${kModelPart}`) {
      problems.push(`_rels/.rels points the model at ${model[0].Target}, not /${kModelPart}`);
    }
  }
}

// The vertices and triangles of one <object>'s <mesh>, checked.
function meshOfObject(object, where, problems) {
  const vertices = elementsIn(object.mesh?.vertices, 'vertex');
  const triangles = elementsIn(object.mesh?.triangles, 'triangle');
  if (!object.mesh) problems.push(`${where} has no <mesh>`);
  const position = new Float64Array(3 * vertices.length);
  let nonFinite = 0;
  vertices.forEach((vertex, i) => {
    ['x', 'y', 'z'].forEach((axis, c) => {
      const value = Number(vertex[axis]);
      if (vertex[axis] === undefined || vertex[axis].trim() === '' || !Number.isFinite(value)) ++nonFinite;
      position[3 * i + c] = value;
    });
  });
  if (nonFinite) problems.push(`${where}: ${nonFinite} vertex coordinates are missing or not finite numbers`);
  const index = new Uint32Array(3 * triangles.length);
  let outOfRange = 0;
  let repeated = 0;
  let firstBad = '';
  triangles.forEach((triangle, t) => {
    const v = [indexAttribute(triangle, 'v1'), indexAttribute(triangle, 'v2'), indexAttribute(triangle, 'v3')];
    if (v.some((i) => !(i < vertices.length))) {
      ++outOfRange;
      firstBad ||= `triangle ${t} (v1=${triangle.v1} v2=${triangle.v2} v3=${triangle.v3})`;
    } else if (v[0] === v[1] || v[1] === v[2] || v[0] === v[2]) {
      ++repeated;
    }
    index.set(v.map((i) => (i < vertices.length ? i : 0)), 3 * t);
  });
  if (outOfRange) {
    problems.push(`${where}: ${outOfRange} triangles index no vertex of the ${vertices.length}, the first ${firstBad}`);
  }
  if (repeated) problems.push(`${where}: ${repeated} triangles repeat a vertex index (the core specification wants three distinct ones)`);
  return { position, index, vertices };
}

export function load3mf(file) {
  const problems = [];
  let files;
  try {
    files = unzipSync(new Uint8Array(readFileSync(file)));
  } catch (error) {
    return { meshes: [], problems: [`not a zip archive fflate can read: ${error.message}`], unit: undefined };
  }
  checkPackageParts(files, problems);
  if (!files[kModelPart]) return { meshes: [], problems, unit: undefined };

  const xml = parseXml(new TextDecoder().decode(files[kModelPart]), kModelPart, problems);
  const model = xml?.model;
  if (!model) {
    if (xml) problems.push(`${kModelPart} has no <model> root (a prefixed root or another element?)`);
    return { meshes: [], problems, unit: undefined };
  }
  if (model.xmlns !== kCoreNamespace) problems.push(`<model> is in namespace ${model.xmlns}, not ${kCoreNamespace}`);
  if (model.unit === undefined) problems.push('<model> has no unit attribute (readers then assume millimeter)');
  else if (!kUnits.includes(model.unit)) problems.push(`<model unit="${model.unit}"> is none of ${kUnits.join(', ')}`);

  const objects = model.resources?.object ?? [];
  const ids = new Set();
  let quantum = 1;
  const meshes = objects.map((object, i) => {
    const where = `<object> ${i} (id ${object.id}, name '${object.name ?? ''}')`;
    const id = indexAttribute(object, 'id');
    if (!(id >= 1)) problems.push(`${where}: its id is not a positive integer`);
    if (ids.has(id)) problems.push(`${where}: its id is used twice`);
    ids.add(id);
    const type = object.type ?? 'model';
    if (!kObjectTypes.includes(type)) problems.push(`${where}: type="${type}" is none of ${kObjectTypes.join(', ')}`);
    const { position, index, vertices } = meshOfObject(object, where, problems);
    quantum = Math.min(quantum, coordinateQuantum(vertices));
    return { name: object.name ?? '', id, type, position, index, attributes: { position: { array: position, itemSize: 3 } } };
  });

  const items = model.build?.item ?? [];
  const built = new Set(items.map((item) => indexAttribute(item, 'objectid')));
  for (const item of items) {
    if (!ids.has(indexAttribute(item, 'objectid'))) problems.push(`<build> has an <item> of objectid ${item.objectid}, no object's id`);
  }
  for (const mesh of meshes) {
    if (!built.has(mesh.id)) problems.push(`object '${mesh.name}' (id ${mesh.id}) is in no <build> <item>: it is not printed`);
  }
  return { meshes, problems, unit: model.unit, quantum };
}

// The finest step the coordinates are written in: 10^-d for the most
// decimals d any coordinate has (a writer of fixed decimals rounds every
// position to that grid; one of shortest round-trip decimals has many).
function coordinateQuantum(vertices) {
  let decimals = 0;
  for (const vertex of vertices) {
    for (const axis of ['x', 'y', 'z']) {
      const m = /^[-+]?\d*(?:\.(\d*))?(?:[eE]([-+]?\d+))?$/.exec((vertex[axis] ?? '').trim());
      if (m) decimals = Math.max(decimals, (m[1] ?? '').length - Number(m[2] ?? 0));
    }
  }
  return 10 ** -decimals;
}
