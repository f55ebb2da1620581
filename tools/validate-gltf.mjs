// Validates glTF files with Khronos' glTF-Validator (npm package gltf-validator, installed in
// tools/node_modules by tools/dev.sh) and prints one JSON line per file:
//   {"file": ..., "errors": N, "warnings": N, "infos": N, "hints": N, "messages": [...]}
// Exit code 0 when every file has no errors, 1 when some file has errors, 2 on bad usage or when
// a file cannot be read at all. External resources (.bin, textures) are read beside the file.
//   node tools/validate-gltf.mjs FILE.glb|FILE.gltf...
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node tools/validate-gltf.mjs FILE.glb|FILE.gltf...');
  process.exit(2);
}
let status = 0;
for (const file of files) {
  try {
    const bytes = new Uint8Array(fs.readFileSync(file));
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 0,
      externalResourceFunction: (uri) =>
        new Promise((resolve, reject) => {
          const resource = path.resolve(path.dirname(file), decodeURIComponent(uri));
          fs.readFile(resource, (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
        }),
    });
    const issues = report.issues;
    const messages = issues.messages.slice(0, 20).map((m) => `${m.severity} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
    console.log(JSON.stringify({ file, errors: issues.numErrors, warnings: issues.numWarnings,
      infos: issues.numInfos, hints: issues.numHints, messages }));
    if (issues.numErrors > 0) status = Math.max(status, 1);
  } catch (e) {
    console.log(JSON.stringify({ file, errors: -1, messages: [String(e)] }));
    status = 2;
  }
}
process.exit(status);
