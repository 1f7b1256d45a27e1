// The Khronos glTF-Validator (npm gltf-validator) on one .glb: prints its report's counts as JSON.
// node tests/clients/validate_gltf.js FILE.glb
const validator = require('gltf-validator');
const fs = require('fs');
const data = new Uint8Array(fs.readFileSync(process.argv[2]));
validator.validateBytes(data, {maxIssues: 50}).then(r => {
  console.log(JSON.stringify({errors: r.issues.numErrors, warnings: r.issues.numWarnings, infos: r.issues.numInfos,
                              messages: r.issues.messages.filter(m => m.severity <= 1).slice(0, 10)}));
}, e => { console.error(String(e)); process.exit(1); });
