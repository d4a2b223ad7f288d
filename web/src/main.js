// The xacrokit view page: follows the server's state (long polling) and keeps the 3D view and panels in step.
import { View3D } from './scene.js';
import { Panels } from './panels.js';

const view = new View3D(document.getElementById('canvas'));
const panels = new Panels({
  onJoint: (name, value) => view.setJoint(name, value),
  onReset: () => { view.resetJoints(); panels.jointValues(view.movableJoints()); },
  onFit: () => view.fit(),
  onFrames: (visible) => view.showFrames(visible),
});

// What the page shows; tests read it through window.__xacrokit.
const shown = {
  version: -1, modelVersion: -1, robotName: '', error: null, pageError: null,
  checks: null, failures: [], loads: 0,
};

function sleep(ms) {
  return new Promise((resolve) => setTimeout(resolve, ms));
}

async function showModel(model) {
  try {
    shown.failures = await view.show(model.urdf, model.version);
    shown.pageError = null;
  } catch (err) {
    // The URDF expanded but does not make a robot (e.g. a joint names a missing link): keep the old one.
    shown.pageError = {
      headline: `error: the page cannot build a robot from the expanded URDF: ${err.message || err}`,
      text: 'The expansion succeeded, but the URDF is not a valid robot tree. Run `xacrokit check` for details.',
    };
    return;
  }
  shown.modelVersion = model.version;
  shown.robotName = model.name;
  shown.checks = model.checks;
  shown.loads += 1;
  panels.joints(view.movableJoints());
  panels.findings(model.checks);
  panels.problems(model, shown.failures);
}

async function apply(state, fresh) {
  const model = state.model;
  const changed = fresh || (model && model.version !== shown.modelVersion);
  if (model && changed && model.urdf !== undefined) await showModel(model);
  shown.version = state.version;
  shown.error = state.error;
  panels.header(state, shown.robotName || (model && model.name));
  panels.error(state.error || shown.pageError, shown.modelVersion >= 0);
  panels.files(state.watching || []);
  const links = view.robot ? Object.keys(view.robot.links).length : 0;
  const joints = view.robot ? Object.keys(view.robot.joints).length : 0;
  // The time shows that a save was picked up; the first view (and the README's screenshot) has none.
  const when = shown.version > 1 ? ` — updated ${new Date().toLocaleTimeString()}` : '';
  panels.status(view.robot ? `${shown.robotName}: ${links} links, ${joints} joints${when}` : 'No model yet');
}

// Long polling: each answer comes when the server's state has moved past `after`. After a
// reconnection (the server may have restarted, its versions starting again) the model is fetched anew.
async function follow() {
  let after = null;
  for (;;) {
    const fresh = after === null;
    const query = new URLSearchParams({ model: String(fresh ? -1 : shown.modelVersion) });
    if (!fresh) query.set('after', String(after));
    try {
      const response = await fetch(`/api/state?${query}`, { cache: 'no-store' });
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      const state = await response.json();
      panels.connected(true);
      await apply(state, fresh);
      after = state.version;
    } catch (err) {
      panels.connected(false);
      after = null;
      await sleep(1000);
    }
  }
}

window.__xacrokit = {
  get version() { return shown.version; },
  get modelVersion() { return shown.modelVersion; },
  get loads() { return shown.loads; },
  get robotName() { return shown.robotName; },
  get error() { return shown.error || shown.pageError; },
  get checks() { return shown.checks; },
  get failures() { return shown.failures; },
  get renders() { return view.renders; },
  get drawnVersion() { return view.drawnVersion; },
  get framesVisible() { return view.framesVisible && view.frames.some((f) => f.visible); },
  joints: () => view.movableJoints().map((j) => ({ ...j, range: [...j.range] })),
  links: () => (view.robot ? Object.keys(view.robot.links) : []),
  linkPosition: (name) => view.linkPosition(name),
  linkMatrix: (name) => view.linkMatrix(name),
  meshCount: (name) => view.meshCount(name),
  frames: () => view.frames.length,
  camera: () => view.cameraState(),
};

follow();
