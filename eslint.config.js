// TypeScript lint (npm test runs it): ESLint's and typescript-eslint's
// recommended rules, with the few exceptions below, each with its reason.
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  // Built output, the generated bindings and types (checked against Rust instead), caches.
  { ignores: ['dist/', 'build/', 'node_modules/', 'wasm-core/', 'web/core/generated/', '.tomolimb-cache/', '**/*.mjs', '**/*.js'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    rules: {
      // `_name` marks an argument a signature needs but the body does not.
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  {
    files: ['tests/**/*.ts'],
    rules: {
      // Fakes stand in for workers and browser objects with partial shapes.
      '@typescript-eslint/no-explicit-any': 'off',
    },
  },
);
