// Words used across the app: the language and unit switches.
import type { Section } from '../index.js';

const section: Section = {
  en: {
    'app.language': 'Language',
    'app.units': 'Units',
    'units.mm': 'millimetres (mm)',
    'units.cm': 'centimetres (cm)',
    'units.in': 'inches (in)',
  },
  ms: {
    'app.language': 'Bahasa',
    'app.units': 'Unit',
    'units.mm': 'milimeter (mm)',
    'units.cm': 'sentimeter (cm)',
    'units.in': 'inci (in)',
  },
  fr: {
    'app.language': 'Langue',
    'app.units': 'Unités',
    'units.mm': 'millimètres (mm)',
    'units.cm': 'centimètres (cm)',
    'units.in': 'pouces (in)',
  },
  es: {
    'app.language': 'Idioma',
    'app.units': 'Unidades',
    'units.mm': 'milímetros (mm)',
    'units.cm': 'centímetros (cm)',
    'units.in': 'pulgadas (in)',
  },
};
export default section;
