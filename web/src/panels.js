// The side panel: the diagnostic, one slider per movable joint, the check findings, warnings and watched files.
// Every text from the server is set with textContent: file contents never become markup.

function element(tag, className, text) {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined && text !== null) node.textContent = text;
  return node;
}

function $(id) {
  return document.getElementById(id);
}

function formatValue(type, value) {
  if (type === 'prismatic') return `${value.toFixed(4)} m`;
  return `${value.toFixed(3)} rad (${((value * 180) / Math.PI).toFixed(1)}°)`;
}

export class Panels {
  constructor({ onJoint, onReset, onFit, onFrames }) {
    this.onJoint = onJoint;
    this.sliders = new Map();
    $('reset').addEventListener('click', () => onReset());
    $('fit').addEventListener('click', () => onFit());
    $('frames').addEventListener('change', (event) => onFrames(event.target.checked));
  }

  header(state, robotName) {
    $('robot-name').textContent = robotName || 'xacrokit view';
    $('input').textContent = state.input || '';
    document.title = `${robotName || state.input || 'robot'} — xacrokit view`;
  }

  error(report, hasModel) {
    $('error').hidden = !report;
    if (!report) return;
    $('error-title').textContent = hasModel
      ? 'Expansion failed — showing the last good model'
      : 'Expansion failed — nothing to show yet';
    $('error-headline').textContent = report.headline;
    // The rest of the gcc-style report: excerpt with its caret, stack, hint (kept in columns).
    const lines = String(report.text || '').split('\n');
    if (lines[0] === report.headline) lines.shift();
    $('error-text').textContent = lines.join('\n');
  }

  joints(joints) {
    const list = $('joint-list');
    list.replaceChildren();
    this.sliders.clear();
    $('no-joints').hidden = joints.length > 0;
    for (const joint of joints) list.append(this.slider(joint));
  }

  slider(joint) {
    const [min, max] = joint.range;
    const row = element('div', 'joint');
    const label = element('label', 'row');
    const name = element('span', 'name', joint.name);
    const value = element('span', 'value', formatValue(joint.type, joint.value));
    const input = element('input');
    input.type = 'range';
    input.min = String(min);
    input.max = String(max);
    input.step = String(max > min ? (max - min) / 1000 : 1);
    input.value = String(joint.value);
    input.disabled = !(max > min);
    input.dataset.joint = joint.name;
    input.setAttribute('aria-label', joint.name);
    input.addEventListener('input', () => {
      const v = Number(input.value);
      value.textContent = formatValue(joint.type, v);
      this.onJoint(joint.name, v);
    });
    label.append(name, value);
    row.append(label, input);
    this.sliders.set(joint.name, { input, value, type: joint.type });
    return row;
  }

  jointValues(joints) {
    for (const joint of joints) {
      const slider = this.sliders.get(joint.name);
      if (!slider) continue;
      slider.input.value = String(joint.value);
      slider.value.textContent = formatValue(slider.type, joint.value);
    }
  }

  findings(checks) {
    const list = $('finding-list');
    list.replaceChildren();
    const note = $('findings-note');
    const count = $('findings-count');
    if (!checks || !checks.available) {
      count.textContent = '';
      note.textContent = checks ? checks.reason : 'no model yet';
      return;
    }
    const findings = checks.findings || [];
    count.textContent = `(${findings.length})`;
    note.textContent = findings.length ? '' : 'No findings: xacrokit check is happy.';
    for (const finding of findings) list.append(this.finding(finding));
  }

  finding(finding) {
    const severity = String(finding.severity || 'info').toLowerCase();
    const item = element('li', severity);
    item.append(element('span', 'severity', severity), document.createTextNode(finding.message || ''));
    if (finding.location) item.append(element('span', 'where', finding.location));
    const stack = Array.isArray(finding.stack) ? finding.stack.join('\n') : finding.stack;
    if (stack) item.append(element('span', 'where stack', stack));
    const detail = [finding.path, finding.check && `(${finding.check})`].filter(Boolean).join(' ');
    if (detail) item.append(element('span', 'where', detail));
    if (finding.hint) item.append(element('span', 'hint', `hint: ${finding.hint}`));
    return item;
  }

  problems(model, failures) {
    const items = [];
    for (const failure of failures) items.push([`mesh not shown: ${failure.file}`, failure.message]);
    for (const [name, why] of Object.entries(model.unresolved || {})) {
      items.push([`package '${name}' not resolved`, why]);
    }
    for (const warning of model.warnings || []) items.push([warning.split('\n')[0], warning]);
    const list = $('problem-list');
    list.replaceChildren();
    for (const [title, detail] of items) {
      const item = element('li', 'warning', title);
      if (detail && detail !== title) item.append(element('pre', '', detail));
      list.append(item);
    }
    $('problems').hidden = items.length === 0;
  }

  files(paths) {
    $('files-count').textContent = `(${paths.length})`;
    $('file-list').replaceChildren(...paths.map((p) => element('li', '', p)));
  }

  status(text) {
    $('status').textContent = text;
  }

  connected(ok) {
    $('connection').hidden = ok;
  }
}
