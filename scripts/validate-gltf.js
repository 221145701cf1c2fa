#!/usr/bin/env node
// Validates glTF 2.0 files (.glb or .gltf) with the Khronos glTF validator's JS API and prints
// a short report per file. Exits 0 when no file has errors, 1 when one has, 2 on bad usage.
//
//   node scripts/validate-gltf.js [--json] [--modules DIR] FILE...
//
// The validator is the npm package `gltf-validator`; scripts/install-deps installs it under
// build/tools (DIR defaults to that, then to the normal Node module search).
'use strict';
const fs = require('fs');
const path = require('path');

const args = process.argv.slice(2);
let json = false;
let modules = path.join(__dirname, '..', 'build', 'tools', 'node_modules');
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--json') json = true;
  else if (args[i] === '--modules') modules = args[++i];
  else files.push(args[i]);
}
if (files.length === 0) {
  console.error('usage: validate-gltf.js [--json] [--modules DIR] FILE...');
  process.exit(2);
}

let validator;
try {
  validator = require(path.join(modules, 'gltf-validator'));
} catch (e) {
  try {
    validator = require('gltf-validator');
  } catch (e2) {
    console.error('validate-gltf: gltf-validator not found (run scripts/install-deps): ' + e2);
    process.exit(77);
  }
}

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 1000,
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)),
                  (err, data) => err ? reject(err.toString()) : resolve(new Uint8Array(data)));
    }),
  });
  const issues = report.issues;
  if (json) {
    console.log(JSON.stringify(report, null, 2));
  } else {
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
                `${issues.numInfos} infos, ${issues.numHints} hints`);
    for (const m of issues.messages) {
      const severity = ['error', 'warning', 'info', 'hint'][m.severity] || m.severity;
      console.log(`  ${severity} ${m.code} ${m.pointer || ''}: ${m.message}`);
    }
  }
  return issues.numErrors;
}

(async () => {
  let errors = 0;
  for (const f of files) {
    try {
      errors += await validate(f);
    } catch (e) {
      console.error(`${f}: cannot validate: ${e}`);
      errors += 1;
    }
  }
  process.exit(errors > 0 ? 1 : 0);
})();
