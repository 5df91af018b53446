// The camera set-up form: what is wrong with a field, and the focal length's hint.
import type { Section } from '../index.js';

const section: Section = {
  en: {
    'form.not_a_number': "{label}: \"{text}\" is not a number",
    'form.list_not_a_number': "{label}: \"{text}\" is not a number; separate them with commas, e.g. 20, 40, 60",
    'form.rig_gone': "{label}: that one is no longer saved on this device; choose another",
    'form.distance_needed': "Enter the camera distance (tape-measured from the lens to the turntable axis), or the measured height of the model under More settings",
    'form.focal_from_exif': "Read from the photos (EXIF).",
    'form.focal_photos_say': "The photos say {px} px.",
    'form.focal_not_recorded': "The photos do not record it: enter it (pixels), or ask for help with your camera model.",
  },
  ms: {
    'form.not_a_number': "{label}: \"{text}\" bukan nombor",
    'form.list_not_a_number': "{label}: \"{text}\" bukan nombor; pisahkan dengan koma, cth. 20, 40, 60",
    'form.rig_gone': "{label}: yang itu tidak lagi disimpan pada peranti ini; pilih yang lain",
    'form.distance_needed': "Masukkan jarak kamera (diukur dengan pita dari kanta ke paksi meja putar), atau ketinggian model yang diukur di bawah Tetapan lain",
    'form.focal_from_exif': "Dibaca daripada foto (EXIF).",
    'form.focal_photos_say': "Foto menyatakan {px} px.",
    'form.focal_not_recorded': "Foto tidak merekodkannya: masukkannya (piksel), atau minta bantuan tentang model kamera anda.",
  },
  fr: {
    'form.not_a_number': "{label} : « {text} » n'est pas un nombre",
    'form.list_not_a_number': "{label} : « {text} » n'est pas un nombre ; séparez-les par des virgules, p. ex. 20, 40, 60",
    'form.rig_gone': "{label} : celle-ci n'est plus enregistrée sur cet appareil ; choisissez-en une autre",
    'form.distance_needed': "Saisissez la distance de la caméra (mesurée au mètre ruban de l'objectif à l'axe du plateau), ou la hauteur mesurée du modèle dans Autres réglages",
    'form.focal_from_exif': "Lue dans les photos (EXIF).",
    'form.focal_photos_say': "Les photos indiquent {px} px.",
    'form.focal_not_recorded': "Les photos ne l'enregistrent pas : saisissez-la (en pixels), ou demandez de l'aide pour votre modèle d'appareil.",
  },
  es: {
    'form.not_a_number': "{label}: «{text}» no es un número",
    'form.list_not_a_number': "{label}: «{text}» no es un número; sepárelos con comas, p. ej. 20, 40, 60",
    'form.rig_gone': "{label}: ese ya no está guardado en este dispositivo; elija otro",
    'form.distance_needed': "Escriba la distancia de la cámara (medida con cinta desde el objetivo hasta el eje de la plataforma), o la altura medida del modelo en Más ajustes",
    'form.focal_from_exif': "Leída de las fotos (EXIF).",
    'form.focal_photos_say': "Las fotos indican {px} px.",
    'form.focal_not_recorded': "Las fotos no la registran: escríbala (en píxeles), o pida ayuda sobre su modelo de cámara.",
  },
};
export default section;
