// Vite defaults, except: top-level await needs an ES2022 target, and the build goes to the
// ignored tests/vite-app/dist.
import { defineConfig } from "vite";

export default defineConfig({
  build: { target: "es2022", outDir: "dist", emptyOutDir: true },
  logLevel: "warn",
});
