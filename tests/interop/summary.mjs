// The lines `swept build`, `swept check` and `swept demo` print for each
// surface, read back as the expectations a written file is checked against:
//
//   MODEL.swp: srev 'vase': 2049 vertices, 4032 triangles, open, area 11.4024: ok
//   MODEL.swp: gcyl 'knot': 4608 vertices, 9216 triangles, closed, volume 7.88766, area 53.0317: ok
//
// Volumes and areas are printed to a few significant digits: each keeps its
// text, so that a comparison can allow for the rounding of the last digit.
// With -v swept also prints them to every digit on standard error,
//
//   swept build: MODEL.swp: gcyl 'knot': volume 7.8876612345678901, area 53.031712345678901
//
// and withExactNumbers puts those in place of the rounded ones.

const kSurfaceLine =
  /^(?<model>.*?): (?<kind>\S+) '(?<name>.*)': (?<vertices>\d+) vertices, (?<triangles>\d+) triangles, (?<closure>closed|open)(?:, volume (?<volume>\S+))?, area (?<area>[^\s:]+)/;

const kExactLine =
  /^swept \S+: (?<model>.*?): (?<kind>\S+) '(?<name>.*)': (?:volume (?<volume>\S+), )?area (?<area>\S+)$/;

// The surfaces with the volumes and areas of -v's lines in `stderr`, where
// there are such lines for them.
export function withExactNumbers(surfaces, stderr) {
  const exact = new Map();
  for (const line of stderr.split('\n')) {
    const m = kExactLine.exec(line);
    if (m) exact.set(`${m.groups.kind} '${m.groups.name}'`, m.groups);
  }
  return surfaces.map((s) => {
    const e = exact.get(`${s.kind} '${s.name}'`);
    if (!e) return s;
    const volume = e.volume === undefined ? {} : { volume: Number(e.volume), volumeText: e.volume };
    return { ...s, ...volume, area: Number(e.area), areaText: e.area };
  });
}

// One expectation per surface line of `text`, in the printed order.
export function parseSummary(text) {
  const surfaces = [];
  for (const line of text.split('\n')) {
    const m = kSurfaceLine.exec(line);
    if (!m) continue;
    const g = m.groups;
    surfaces.push({
      name: g.name,
      kind: g.kind,
      vertices: Number(g.vertices),
      triangles: Number(g.triangles),
      closed: g.closure === 'closed',
      volume: g.volume === undefined ? undefined : Number(g.volume),
      volumeText: g.volume,
      area: Number(g.area),
      areaText: g.area,
    });
  }
  return surfaces;
}

// An expectation given on the command line: NAME:TRIANGLES:VERTICES:closed:VOLUME
// or NAME:TRIANGLES:VERTICES:open.
export function parseExpectation(spec) {
  const parts = spec.split(':');
  if (parts.length < 4) throw new Error(`--expect ${spec}: want NAME:TRIANGLES:VERTICES:closed:VOLUME or NAME:TRIANGLES:VERTICES:open`);
  const [name, triangles, vertices, closure, volume] = parts;
  const closed = closure === 'closed';
  if (!closed && closure !== 'open') throw new Error(`--expect ${spec}: the fourth field is closed or open`);
  if (closed && volume === undefined) throw new Error(`--expect ${spec}: a closed surface needs its volume`);
  return {
    name,
    triangles: Number(triangles),
    vertices: Number(vertices),
    closed,
    volume: closed ? Number(volume) : undefined,
    volumeText: closed ? volume : undefined,
  };
}

// Half a unit in the last printed digit of a decimal number: the most its
// printing can have rounded it by.
export function printedRounding(text) {
  const m = /^[-+]?(\d*)(?:\.(\d*))?(?:[eE]([-+]?\d+))?$/.exec(text);
  if (!m) return 0;
  const decimals = m[2] ? m[2].length : 0;
  const exponent = m[3] ? Number(m[3]) : 0;
  return 0.5 * 10 ** (exponent - decimals);
}
