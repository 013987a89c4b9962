// The skinned vertex positions of a glTF file as three.js computes them: its GLTFLoader reads
// the file (npm three, pinned in tools/three, installed by scripts/setup.sh), the node
// hierarchy gives the bones' world matrices, and SkinnedMesh.getVertexPosition blends them
// by JOINTS_0/WEIGHTS_0 (three reads 4 influences). Nothing here is RigStudio's code, so a
// bug shared by RigStudio's writer and reader cannot cancel out.
//   node tests/support/skin_with_three.mjs FILE [--clip NAME] > positions.json
// Prints {"vertices": N, "positions": [x0, y0, z0, x1, ...]} for the first skinned mesh, in the
// file's vertex order (its POSITION accessor). With --clip, the named animation is applied at
// its first key. Exit status: 0 done, 1 unreadable or no skinned mesh, 2 three not installed.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const file = args[0];
const clipAt = args.indexOf('--clip');
const clipName = clipAt >= 0 ? args[clipAt + 1] : null;
const here = dirname(fileURLToPath(import.meta.url));
const modules = join(here, '..', '..', 'tools', 'three', 'node_modules');

let THREE, GLTFLoader;
try {
    // The ES module build: the same module instance GLTFLoader's own `import 'three'` gets.
    THREE = await import(pathToFileURL(join(modules, 'three', 'build', 'three.module.js')).href);
    ({ GLTFLoader } = await import(pathToFileURL(join(modules, 'three', 'examples', 'jsm', 'loaders', 'GLTFLoader.js')).href));
} catch (e) {
    console.error(`skin_with_three: three is not installed in ${modules} (run scripts/setup.sh): ${e.message}`);
    process.exit(2);
}

// Textures do not move vertices, and decoding images needs a browser: every texture is a blank one.
class BlankTextures {
    constructor() { this.name = 'rigstudio_blank_textures'; }
    loadTexture() { return Promise.resolve(new THREE.Texture()); }
}

function fail(message) {
    console.error(`skin_with_three: ${file}: ${message}`);
    process.exit(1);
}

let bytes;
try {
    bytes = readFileSync(file);
} catch (e) {
    fail(e.message);
}
const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const loader = new GLTFLoader();
loader.register(() => new BlankTextures());
loader.parse(data, '', (gltf) => {
    const root = gltf.scene;
    if (clipName !== null) {
        const clip = gltf.animations.find((a) => a.name === clipName);
        if (!clip) fail(`no animation named '${clipName}'`);
        const mixer = new THREE.AnimationMixer(root);
        mixer.clipAction(clip).play();
        mixer.setTime(0);
    }
    root.updateMatrixWorld(true);
    let mesh = null;
    root.traverse((o) => { if (!mesh && o.isSkinnedMesh) mesh = o; });
    if (!mesh) fail('no skinned mesh');
    const count = mesh.geometry.attributes.position.count;
    const out = new Array(count * 3);
    const v = new THREE.Vector3();
    for (let i = 0; i < count; ++i) {
        mesh.getVertexPosition(i, v);
        v.applyMatrix4(mesh.matrixWorld);
        out[3 * i] = v.x;
        out[3 * i + 1] = v.y;
        out[3 * i + 2] = v.z;
    }
    process.stdout.write(JSON.stringify({ vertices: count, positions: out }) + '\n');
}, (e) => fail(e.message || String(e)));
