// Embeds a report-data JSON into the built template, exactly as triflock::io::RenderReport does:
//   node dev/embed.mjs DATA.json OUT.html [TEMPLATE=dist/report.html]
import { readFileSync, writeFileSync } from 'node:fs';

const [dataPath, outPath, templatePath = 'dist/report.html'] = process.argv.slice(2);
if (!dataPath || !outPath) {
  console.error('usage: node dev/embed.mjs DATA.json OUT.html [TEMPLATE]');
  process.exit(2);
}
const tag = (body) => `<script type="application/json" id="triflock-data">${body}</script>`;
const placeholder = tag('__TRIFLOCK_DATA__');
const template = readFileSync(templatePath, 'utf8');
const at = template.indexOf(placeholder);
if (at < 0) throw new Error(`${templatePath}: data placeholder not found`);
const json = JSON.stringify(JSON.parse(readFileSync(dataPath, 'utf8')))
  .replace(/</g, '\\u003c')
  .replace(/\u2028/g, '\\u2028')
  .replace(/\u2029/g, '\\u2029');
writeFileSync(outPath, template.slice(0, at) + tag(json) + template.slice(at + placeholder.length));
