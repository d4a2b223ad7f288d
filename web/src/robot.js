// URDF text to a three.js robot, with meshes (STL, DAE, OBJ) fetched from the xacrokit view server only.
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';

const PACKAGE = 'xacrokit-package:';
const SCHEME = /^[a-z][a-z0-9+.-]*:/i;

function encodePath(path) {
  return path.split('/').map((part) => encodeURIComponent(part)).join('/');
}

// Where the page fetches a file the URDF names: package:// → /pkg/, file:// → /file/, relative → /rel/.
export function serverUrl(url) {
  if (url.startsWith(PACKAGE)) return '/pkg/' + encodePath(url.slice(PACKAGE.length));
  if (/^file:\/\//i.test(url)) {
    const raw = url.replace(/^file:\/\/[^/]*/i, '');
    let path = raw;
    try { path = decodeURIComponent(raw); } catch { /* keep it as written */ }
    return '/file' + encodePath(path);
  }
  if (url.startsWith(window.location.origin + '/')) return url;
  if (SCHEME.test(url)) return url;   // blob:, data:; anything remote is refused by the page's policy
  if (url.startsWith('/')) return '/file' + encodePath(url);
  return '/rel/' + encodePath(url);
}

// How the URDF named a file, for messages.
export function urdfName(url) {
  return url.startsWith(PACKAGE) ? 'package://' + url.slice(PACKAGE.length) : url;
}

function meshLoader(path, manager, material, done) {
  const failed = (err) => done(null, err || new Error('could not load'));
  if (/\.stl$/i.test(path)) {
    new STLLoader(manager).load(path, (geometry) => {
      geometry.computeVertexNormals();
      done(new THREE.Mesh(geometry, material));
    }, null, failed);
  } else if (/\.dae$/i.test(path)) {
    new ColladaLoader(manager).load(path, (dae) => done(dae.scene), null, failed);
  } else if (/\.obj$/i.test(path)) {
    new OBJLoader(manager).load(path, (group) => {
      group.traverse((node) => { if (node.isMesh) node.material = material; });
      done(group);
    }, null, failed);
  } else {
    failed(new Error('no loader for this kind of mesh (STL, DAE and OBJ are shown)'));
  }
}

function describe(err) {
  if (!err) return 'could not load';
  const text = err.message || String(err);
  return /\b404\b/.test(text) ? 'not found in the package folders the server may read' : text;
}

// Parse the URDF; the promise resolves with the robot once every mesh has loaded or failed.
export function buildRobot(urdf, onProgress) {
  return new Promise((resolve, reject) => {
    const manager = new THREE.LoadingManager();
    manager.setURLModifier(serverUrl);
    manager.onProgress = () => onProgress();
    const loader = new URDFLoader(manager);
    loader.packages = (name) => PACKAGE + name;
    loader.workingPath = '';
    const failures = [];
    let pending = 0;
    let robot = null;
    const settle = () => { if (robot && pending === 0) resolve({ robot, failures }); };
    loader.loadMeshCb = (path, mgr, material, done) => {
      pending += 1;
      meshLoader(path, mgr, material, (object, err) => {
        if (err) failures.push({ file: urdfName(path), message: describe(err) });
        done(object);
        pending -= 1;
        settle();
      });
    };
    try {
      robot = loader.parse(urdf);
    } catch (err) {
      reject(err);
      return;
    }
    settle();
  });
}
