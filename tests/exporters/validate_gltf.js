// Validates a .glb with the Khronos glTF validator (npm package gltf-validator).
// Usage: node validate_gltf.js VALIDATOR_DIR FILE.glb
// Prints "errors N warnings N infos N hints N" and each issue; exits 0 when validation ran
// (the caller judges the counts), 2 when the validator or the file cannot be loaded.
const fs = require("fs");
const path = require("path");

const [validatorDir, file] = process.argv.slice(2);
let validator;
try {
  validator = require(path.join(validatorDir, "node_modules", "gltf-validator"));
} catch (e) {
  console.error("validate_gltf: cannot load gltf-validator from " + validatorDir + ": " + e.message);
  process.exit(2);
}
const bytes = new Uint8Array(fs.readFileSync(file));
validator
  .validateBytes(bytes, { uri: path.basename(file), maxIssues: 100 })
  .then((report) => {
    const i = report.issues;
    console.log(`validator ${report.validatorVersion}`);
    console.log(`errors ${i.numErrors} warnings ${i.numWarnings} infos ${i.numInfos} hints ${i.numHints}`);
    for (const m of i.messages) console.log(`  [${m.severity}] ${m.code} ${m.pointer || ""}: ${m.message}`);
  })
  .catch((error) => {
    console.error("validate_gltf: " + error);
    process.exit(2);
  });
