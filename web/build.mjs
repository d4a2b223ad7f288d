// Bundles the viewer page into ../src/xacrokit/viewer_assets/ (a build product, never committed).
import { build } from 'esbuild';
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = join(here, '..', 'src', 'xacrokit', 'viewer_assets');
const licensed = ['three', 'urdf-loader'];

rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
await build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  format: 'esm',
  target: ['es2020'],
  minify: true,
  legalComments: 'eof',
  outfile: join(out, 'viewer.js'),
  logLevel: 'warning',
});
for (const name of ['index.html', 'viewer.css', 'favicon.svg']) {
  copyFileSync(join(here, 'src', name), join(out, name));
}
const notices = licensed.map((name) => {
  const folder = join(here, 'node_modules', name);
  const meta = JSON.parse(readFileSync(join(folder, 'package.json'), 'utf8'));
  const file = ['LICENSE', 'LICENSE.md', 'LICENSE.txt'].map((f) => join(folder, f)).find(existsSync);
  const repository = meta.repository?.url ?? meta.repository ?? meta.homepage ?? '';
  const text = file ? readFileSync(file, 'utf8').trim()
    : `License: ${meta.license} (the package ships no license file; see ${repository}).`;
  return `${name} ${meta.version} (${meta.license})\n\n${text}\n`;
});
writeFileSync(join(out, 'THIRD_PARTY_LICENSES.txt'),
  'The viewer bundle (viewer.js) contains these packages from npm:\n\n' + notices.join('\n---\n\n'));
console.log(`viewer assets written to ${out}`);
