// What the three.js clients (skin_with_three.mjs, joints_with_three.mjs) share: three's own
// GLTFLoader (npm three, pinned in tools/three, installed by scripts/setup.sh) reading a file,
// with blank textures. Nothing here is RigStudio's code.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const modules = join(here, '..', '..', 'tools', 'three', 'node_modules');

// Reads `file` with three.js and calls `use(THREE, gltf, fail)`. `tool` names the caller in its
// one-line errors. Exit status: 1 unreadable (or `fail` called), 2 three not installed.
export async function withGltf(tool, file, use) {
    let THREE, GLTFLoader;
    try {
        // The ES module build: the same module instance GLTFLoader's own `import 'three'` gets.
        THREE = await import(pathToFileURL(join(modules, 'three', 'build', 'three.module.js')).href);
        ({ GLTFLoader } = await import(pathToFileURL(join(modules, 'three', 'examples', 'jsm', 'loaders', 'GLTFLoader.js')).href));
    } catch (e) {
        console.error(`${tool}: three is not installed in ${modules} (run scripts/setup.sh): ${e.message}`);
        process.exit(2);
    }
    const fail = (message) => {
        console.error(`${tool}: ${file}: ${message}`);
        process.exit(1);
    };
    // Textures do not move joints or vertices, and decoding images needs a browser: every
    // texture is a blank one.
    class BlankTextures {
        constructor() { this.name = 'rigstudio_blank_textures'; }
        loadTexture() { return Promise.resolve(new THREE.Texture()); }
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
    loader.parse(data, '', (gltf) => use(THREE, gltf, fail), (e) => fail(e.message || String(e)));
}

// The first skinned mesh under `root`, or null.
export function firstSkinnedMesh(root) {
    let mesh = null;
    root.traverse((o) => { if (!mesh && o.isSkinnedMesh) mesh = o; });
    return mesh;
}
