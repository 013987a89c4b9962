// The skinned vertex positions of a glTF file as three.js computes them: its GLTFLoader reads
// the file (npm three, pinned in tools/three, installed by scripts/setup.sh), the node
// hierarchy gives the bones' world matrices, and SkinnedMesh.getVertexPosition blends them
// by JOINTS_0/WEIGHTS_0 (three reads 4 influences). Nothing here is RigStudio's code, so a
// bug shared by RigStudio's writer and reader cannot cancel out.
//   node tests/support/skin_with_three.mjs FILE [--clip NAME] > positions.json
// Prints {"vertices": N, "positions": [x0, y0, z0, x1, ...]} for the first skinned mesh, in the
// file's vertex order (its POSITION accessor). With --clip, the named animation is applied at
// its first key. Exit status: 0 done, 1 unreadable or no skinned mesh, 2 three not installed.
import { firstSkinnedMesh, withGltf } from './three_gltf.mjs';

const args = process.argv.slice(2);
const file = args[0];
const clipAt = args.indexOf('--clip');
const clipName = clipAt >= 0 ? args[clipAt + 1] : null;

await withGltf('skin_with_three', file, (THREE, gltf, fail) => {
    const root = gltf.scene;
    if (clipName !== null) {
        const clip = gltf.animations.find((a) => a.name === clipName);
        if (!clip) fail(`no animation named '${clipName}'`);
        const mixer = new THREE.AnimationMixer(root);
        mixer.clipAction(clip).play();
        mixer.setTime(0);
    }
    root.updateMatrixWorld(true);
    const mesh = firstSkinnedMesh(root);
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
});
