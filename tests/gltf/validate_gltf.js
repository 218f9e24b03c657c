// node validate_gltf.js VALIDATOR_DIR FILE.glb...
// Runs the Khronos glTF-Validator on each file; prints its counts and every
// message; exits 1 when any file has an error or a warning.
const path = require('path');
const fs = require('fs');
const validator = require(path.resolve(process.argv[2]));
(async () => {
  let bad = false;
  for (const file of process.argv.slice(3)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)));
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
    for (const m of i.messages) console.log(`  [${m.severity}] ${m.code} ${m.message} ${m.pointer || ''}`);
    if (i.numErrors > 0 || i.numWarnings > 0) bad = true;
  }
  process.exit(bad ? 1 : 0);
})().catch((e) => { console.error(String(e)); process.exit(2); });
