// The Khronos glTF-Validator (the reference validator of the glTF 2.0
// specification) on a .glb or .gltf file: every error and warning it
// reports fails the check; its infos and hints are printed only.

import validator from 'gltf-validator';

export async function validateGltf(bytes, format, file, report) {
  let result;
  try {
    result = await validator.validateBytes(new Uint8Array(bytes), {
      uri: file,
      format,
      maxIssues: 0,
      // A buffer outside the file: swept embeds them, so none is read.
      externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}: swept's files embed their buffers`)),
    });
  } catch (error) {
    report.fail(`glTF-Validator could not read the file: ${error.message ?? error}`);
    return;
  }
  const { issues } = result;
  const severities = ['error', 'warning', 'info', 'hint'];
  for (const message of issues.messages) {
    const line = `glTF-Validator ${severities[message.severity]} ${message.code} at ${message.pointer ?? message.offset ?? ''}: ${message.message}`;
    if (message.severity <= 1) report.fail(line);
    else report.note(line);
  }
  const info = result.info ?? {};
  report.note(`glTF-Validator ${result.validatorVersion}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
    `${issues.numInfos} infos, ${issues.numHints} hints; generator '${info.generator ?? ''}', ` +
    `${info.drawCallCount ?? '?'} draw calls, ${info.totalTriangleCount ?? '?'} triangles`);
}
