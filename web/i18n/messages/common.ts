// Words used across the app.
import type { Section } from '../index.js';

const section: Section = {
  en: {
    'app.language': 'Language',
    'app.units': 'Units',
  },
  ms: {
    'app.language': 'Bahasa',
    'app.units': 'Unit',
  },
  fr: {
    'app.language': 'Langue',
    'app.units': 'Unités',
  },
  es: {
    'app.language': 'Idioma',
    'app.units': 'Unidades',
  },
};
export default section;
