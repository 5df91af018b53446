// Words used across the app: the language and unit switches.
import type { Section } from '../index.js';

const section: Section = {
  en: {
    // Between the numbers of a list (French and Spanish write 12,5 ; 20 since their decimals take the comma).
    'app.list_separator': ', ',
    // A sentence about a field, a photo or a file: its name, then what is wrong.
    'app.subject_problem': '{subject}: {problem}',
    'app.language': 'Language',
    'app.units': 'Units',
    'units.mm': 'millimetres (mm)',
    'units.cm': 'centimetres (cm)',
    'units.in': 'inches (in)',
  },
  ms: {
    // Between the numbers of a list (French and Spanish write 12,5 ; 20 since their decimals take the comma).
    'app.list_separator': ', ',
    // A sentence about a field, a photo or a file: its name, then what is wrong.
    'app.subject_problem': '{subject}: {problem}',
    'app.language': 'Bahasa',
    'app.units': 'Unit',
    'units.mm': 'milimeter (mm)',
    'units.cm': 'sentimeter (cm)',
    'units.in': 'inci (in)',
  },
  fr: {
    // Between the numbers of a list (French and Spanish write 12,5 ; 20 since their decimals take the comma).
    'app.list_separator': ' ; ',
    // A sentence about a field, a photo or a file: its name, then what is wrong.
    'app.subject_problem': '{subject} : {problem}',
    'app.language': 'Langue',
    'app.units': 'Unités',
    'units.mm': 'millimètres (mm)',
    'units.cm': 'centimètres (cm)',
    'units.in': 'pouces (in)',
  },
  es: {
    // Between the numbers of a list (French and Spanish write 12,5 ; 20 since their decimals take the comma).
    'app.list_separator': '; ',
    // A sentence about a field, a photo or a file: its name, then what is wrong.
    'app.subject_problem': '{subject}: {problem}',
    'app.language': 'Idioma',
    'app.units': 'Unidades',
    'units.mm': 'milímetros (mm)',
    'units.cm': 'centímetros (cm)',
    'units.in': 'pulgadas (in)',
  },
};
export default section;
