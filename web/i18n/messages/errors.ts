// Errors the TypeScript side makes (a set-up file, a processing thread, a photo it cannot read), beside the core's (core.ts).
import type { Section } from '../index.js';

const section: Section = {
  en: {
    'error.rig_empty': "is empty: it should hold a set-up saved by tomolimb",
    'error.rig_not_json': "is not valid JSON: save the set-up again, or correct it in a text editor",
    'error.rig_not_json_line': "is not valid JSON (near line {line}): save the set-up again, or correct it in a text editor",
    'error.rig_not_object': "does not hold a set-up: it should be a JSON object such as {\"tomolimb_rig\": 1, \"distance_mm\": 750}",
    'error.rig_no_field': "has no field \"{field}\"",
    'error.rig_no_field_of': "has no field \"{field}\" (its fields are {fields})",
    'error.rig_field': "{field} {problem}",
    'error.worker_crashed': "A processing thread stopped unexpectedly ({detail}). It has been restarted: please try again.",
    'error.photo_unreadable': "cannot be read ({detail})",
  },
  ms: {
    'error.rig_empty': "kosong: ia sepatutnya mengandungi susunan yang disimpan oleh tomolimb",
    'error.rig_not_json': "bukan JSON yang sah: simpan susunan semula, atau betulkannya dalam penyunting teks",
    'error.rig_not_json_line': "bukan JSON yang sah (berhampiran baris {line}): simpan susunan semula, atau betulkannya dalam penyunting teks",
    'error.rig_not_object': "tidak mengandungi susunan: ia sepatutnya objek JSON seperti {\"tomolimb_rig\": 1, \"distance_mm\": 750}",
    'error.rig_no_field': "tiada medan \"{field}\"",
    'error.rig_no_field_of': "tiada medan \"{field}\" (medannya ialah {fields})",
    'error.rig_field': "{field} {problem}",
    'error.worker_crashed': "Satu bebenang pemprosesan berhenti tanpa diduga ({detail}). Ia telah dimulakan semula: sila cuba lagi.",
    'error.photo_unreadable': "tidak dapat dibaca ({detail})",
  },
  fr: {
    'error.rig_empty': "est vide : il devrait contenir une installation enregistrée par tomolimb",
    'error.rig_not_json': "n'est pas du JSON valide : enregistrez à nouveau l'installation, ou corrigez-la dans un éditeur de texte",
    'error.rig_not_json_line': "n'est pas du JSON valide (vers la ligne {line}) : enregistrez à nouveau l'installation, ou corrigez-la dans un éditeur de texte",
    'error.rig_not_object': "ne contient pas d'installation : ce devrait être un objet JSON tel que {\"tomolimb_rig\": 1, \"distance_mm\": 750}",
    'error.rig_no_field': "n'a pas de champ « {field} »",
    'error.rig_no_field_of': "n'a pas de champ « {field} » (ses champs sont {fields})",
    'error.rig_field': "{field} {problem}",
    'error.worker_crashed': "Un fil de calcul s'est arrêté de façon inattendue ({detail}). Il a été redémarré : réessayez.",
    'error.photo_unreadable': "ne peut pas être lue ({detail})",
  },
  es: {
    'error.rig_empty': "está vacío: debería contener un montaje guardado por tomolimb",
    'error.rig_not_json': "no es un JSON válido: guarde de nuevo el montaje, o corríjalo en un editor de texto",
    'error.rig_not_json_line': "no es un JSON válido (cerca de la línea {line}): guarde de nuevo el montaje, o corríjalo en un editor de texto",
    'error.rig_not_object': "no contiene un montaje: debería ser un objeto JSON como {\"tomolimb_rig\": 1, \"distance_mm\": 750}",
    'error.rig_no_field': "no tiene el campo «{field}»",
    'error.rig_no_field_of': "no tiene el campo «{field}» (sus campos son {fields})",
    'error.rig_field': "{field} {problem}",
    'error.worker_crashed': "Un hilo de proceso se detuvo de forma inesperada ({detail}). Se ha reiniciado: inténtelo de nuevo.",
    'error.photo_unreadable': "no se puede leer ({detail})",
  },
};
export default section;
