// Builds the report template: one self-contained HTML file (all JS and CSS inlined) at
// dist/report.html, holding the data placeholder that triflock::io::RenderReport fills.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';

const PLACEHOLDER = '<script type="application/json" id="triflock-data">__TRIFLOCK_DATA__</script>';

// The C++ side replaces this exact text, so the build fails unless it survives bundling exactly once,
// and fails if anything in the page would load from outside the file.
function checkTemplate() {
  return {
    name: 'triflock-check-template',
    apply: 'build',
    writeBundle(options) {
      const file = join(options.dir, 'report.html');
      const html = readFileSync(file, 'utf8');
      const count = html.split(PLACEHOLDER).length - 1;
      if (count !== 1) throw new Error(`${file}: data placeholder found ${count} times, expected once`);
      const external = html.match(/<(script|link|img|iframe)\b[^>]*\b(src|href)\s*=\s*["']?(?!data:|#)[^"'\s>]+/gi);
      if (external) throw new Error(`${file}: external resource: ${external[0]}`);
    },
  };
}

export default defineConfig({
  base: './',
  publicDir: false,
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2020',
    modulePreload: false,
    reportCompressedSize: false,
    chunkSizeWarningLimit: 4096,
    rollupOptions: { input: 'report.html' },
  },
  plugins: [viteSingleFile({ removeViteModuleLoader: true }), checkTemplate()],
});
