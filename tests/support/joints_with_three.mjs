// The joints' world positions of a glTF file's named animation at given times, as three.js
// plays it: its GLTFLoader reads the file (npm three, pinned in tools/three), an AnimationMixer
// plays the clip (its LINEAR samplers, quaternion slerp), and each bone's matrixWorld gives the
// position. Nothing here is RigStudio's code.
//   node tests/support/joints_with_three.mjs FILE --clip NAME --times T0,T1,... > joints.json
// Prints {"times": [...], "joints": {"NAME": [x0, y0, z0, x1, ...], ...}} (one triple per time)
// for the bones of the first skinned mesh. Exit status: 0 done, 1 unreadable, no skinned mesh
// or no such clip, 2 three not installed.
import { firstSkinnedMesh, withGltf } from './three_gltf.mjs';

const args = process.argv.slice(2);
const file = args[0];
const option = (name) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : null; };
const clipName = option('--clip');
const times = (option('--times') || '0').split(',').map(Number);

await withGltf('joints_with_three', file, (THREE, gltf, fail) => {
    const root = gltf.scene;
    const clip = gltf.animations.find((a) => a.name === clipName);
    if (!clip) fail(`no animation named '${clipName}'`);
    const mesh = firstSkinnedMesh(root);
    if (!mesh) fail('no skinned mesh');
    // Played once and held at its end (a looping action at its duration would wrap to time 0).
    const mixer = new THREE.AnimationMixer(root);
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    const joints = {};
    for (const bone of mesh.skeleton.bones) joints[bone.name] = [];
    const v = new THREE.Vector3();
    for (const t of times) {
        action.reset().play();  // unpaused from the last time's end
        mixer.setTime(t);
        root.updateMatrixWorld(true);
        for (const bone of mesh.skeleton.bones) {
            v.setFromMatrixPosition(bone.matrixWorld);
            joints[bone.name].push(v.x, v.y, v.z);
        }
    }
    process.stdout.write(JSON.stringify({ times, joints }) + '\n');
});
