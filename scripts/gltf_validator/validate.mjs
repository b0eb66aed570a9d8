// Validates one glTF 2.0 asset with the official Khronos glTF validator (npm package
// gltf-validator, pinned in package.json next to this file; scripts/setup.sh installs it).
//
//   node scripts/gltf_validator/validate.mjs FILE
//
// FILE is a .glb or a .gltf. The external resources of a .gltf (buffers, images) are read
// relative to the file; data: URIs are decoded by the validator itself.
//
// Prints one line of JSON to stdout:
//   {"file": "<base name>", "errors": N, "warnings": N, "infos": N, "hints": N,
//    "messages": [{"code": ..., "severity": ..., "pointer": ..., "message": ...}, ...]}
// "messages" lists only the errors and warnings, in the validator's order. "severity" is the
// validator's number (0 error, 1 warning). "pointer" is the JSON pointer of the issue, or null
// where the validator gives none; issues located by a byte offset (GLB framing) also carry
// "offset".
//
// Exit status: 0 when the asset has no errors, 1 when it has errors, 2 on a usage problem, a file
// that cannot be read or gltf-validator not installed (the reason goes to stderr). A .gltf or .glb
// is parsed as its name says; a file named otherwise is detected from its first byte and exits 2
// when it is neither.
//
// Runs on Node.js 18 and later.

import { readFile } from 'node:fs/promises';
import path from 'node:path';

const SEVERITY_ERROR = 0;
const SEVERITY_WARNING = 1;

function fail(message) {
  process.stderr.write(`validate.mjs: ${message}\n`);
  process.exitCode = 2;
}

// Loads an external resource of the asset, given its URI as written in the document.
function loadExternal(assetDir, uri) {
  if (/^[a-z][a-z0-9+.-]*:/i.test(uri)) {
    return Promise.reject(new Error(`not a relative URI: ${uri}`));
  }
  let relative;
  try {
    relative = decodeURIComponent(uri);
  } catch {
    return Promise.reject(new Error(`malformed URI: ${uri}`));
  }
  return readFile(path.resolve(assetDir, relative)).then((data) => new Uint8Array(data));
}

async function main(args) {
  if (args.length !== 1 || args[0] === '' || args[0].startsWith('-')) {
    fail('usage: node validate.mjs FILE.glb|FILE.gltf');
    return;
  }
  const file = args[0];

  let validator;
  try {
    validator = (await import('gltf-validator')).default;
  } catch (error) {
    fail(`gltf-validator is not installed (run scripts/setup.sh): ${error.message}`);
    return;
  }

  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (error) {
    fail(`cannot read ${file}: ${error.message}`);
    return;
  }

  const extension = path.extname(file).toLowerCase();
  const options = {
    uri: path.basename(file),
    maxIssues: 0, // report every issue, so the counts are complete
    writeTimestamp: false,
    externalResourceFunction: (uri) => loadExternal(path.dirname(path.resolve(file)), uri),
  };
  if (extension === '.glb' || extension === '.gltf') options.format = extension.slice(1);

  let report;
  try {
    report = await validator.validateBytes(bytes, options);
  } catch (error) {
    // The validator rejects only arguments it cannot use at all.
    fail(`the validator rejected ${file}: ${error}`);
    return;
  }

  const issues = report.issues;
  const messages = issues.messages
    .filter((m) => m.severity === SEVERITY_ERROR || m.severity === SEVERITY_WARNING)
    .map((m) => {
      const entry = {
        code: m.code,
        severity: m.severity,
        pointer: m.pointer ?? null,
        message: m.message,
      };
      if (m.offset !== undefined) entry.offset = m.offset;
      return entry;
    });

  const summary = {
    file: path.basename(file),
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    messages,
  };
  process.stdout.write(`${JSON.stringify(summary)}\n`);
  process.exitCode = issues.numErrors > 0 ? 1 : 0;
}

main(process.argv.slice(2)).catch((error) => fail(`unexpected failure: ${error?.stack ?? error}`));
