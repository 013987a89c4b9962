// Validates one glTF 2.0 file (.glb or .gltf with embedded buffers) with the Khronos
// glTF-Validator (npm gltf-validator, installed into tools/gltf by scripts/setup.sh) and prints
// one line of JSON: {"errors", "warnings", "infos", "hints", "messages": [errors and warnings]}.
// Exit status: 0 when validated (whatever it found), 1 when the file is unreadable, 2 when the
// validator is not installed.
//   node tests/support/validate_gltf.mjs FILE [--validator DIR]   (DIR: a node_modules folder)
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const args = process.argv.slice(2);
const file = args[0];
if (!file) {
    console.error('usage: validate_gltf.mjs FILE [--validator NODE_MODULES_DIR]');
    process.exit(2);
}
const here = dirname(fileURLToPath(import.meta.url));
const at = args.indexOf('--validator');
const modules = at >= 0 ? resolve(args[at + 1]) : join(here, '..', '..', 'tools', 'gltf', 'node_modules');

let validator;
try {
    validator = createRequire(join(modules, 'noop.js'))('gltf-validator');
} catch (e) {
    console.error(`validate_gltf: gltf-validator is not installed in ${modules} (run scripts/setup.sh)`);
    process.exit(2);
}

let bytes;
try {
    bytes = new Uint8Array(readFileSync(file));
} catch (e) {
    console.error(`validate_gltf: ${file}: ${e.message}`);
    process.exit(1);
}

try {
    // The export is one self-contained file: any external reference is itself a problem.
    const report = await validator.validateBytes(bytes, {
        uri: file,
        maxIssues: 0,
        externalResourceFunction: (uri) => Promise.reject(`external resource ${uri}`),
    });
    const issues = report.issues;
    const messages = issues.messages
        .filter((m) => m.severity <= 1)
        .slice(0, 20)
        .map((m) => ({ code: m.code, severity: m.severity === 0 ? 'error' : 'warning', message: m.message, pointer: m.pointer }));
    console.log(JSON.stringify({
        errors: issues.numErrors, warnings: issues.numWarnings, infos: issues.numInfos, hints: issues.numHints, messages,
    }));
} catch (e) {
    console.error(`validate_gltf: ${file}: ${e}`);
    process.exit(1);
}
