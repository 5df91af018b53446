// What the app saw in each photo: the overlays, the brightness cut, the sinogram and the cross-sections.
import type { Section } from '../index.js';

const section: Section = {
  en: {
    'inspector.no_base_line': "The base line could not be drawn: the photos did not show where the model meets the turntable clearly. Keep the base in view, against the background.",
    'inspector.base_line': "The cyan line is where the model meets the turntable, as the calibrated camera sees it: it should follow the bottom of the model in every photo.",
    'inspector.cut': "This photo was cut at brightness {cut}. Move the slider to preview another cut.",
    'inspector.cut_shaded': "This photo was cut at brightness {cut} (shaded edges down to {low}). Move the slider to preview another cut.",
    'inspector.preview': "Cut {cut}: the outline covers {change}% of the area used.",
    'inspector.preview_edge': "Cut {cut}: the outline covers {change}% of the area used; it touches the photo edge.",
    'inspector.preview_failed': "Cut {cut}: {problem}",
    'inspector.row': "{row} of {rows}",
    'inspector.row_height': "{row} of {rows} (about {height} up at the axis)",
  },
  ms: {
    'inspector.no_base_line': "Garis tapak tidak dapat dilukis: foto tidak menunjukkan dengan jelas di mana model bertemu meja putar. Pastikan tapak kelihatan, berlatarkan latar belakang.",
    'inspector.base_line': "Garis sian ialah tempat model bertemu meja putar, seperti yang dilihat oleh kamera yang ditentukur: ia sepatutnya mengikut bahagian bawah model dalam setiap foto.",
    'inspector.cut': "Foto ini dipisahkan pada ambang kecerahan {cut}. Gerakkan peluncur untuk pratonton ambang lain.",
    'inspector.cut_shaded': "Foto ini dipisahkan pada ambang kecerahan {cut} (tepi berbayang hingga {low}). Gerakkan peluncur untuk pratonton ambang lain.",
    'inspector.preview': "Ambang {cut}: garis luar meliputi {change}% daripada luas yang digunakan.",
    'inspector.preview_edge': "Ambang {cut}: garis luar meliputi {change}% daripada luas yang digunakan; ia menyentuh tepi foto.",
    'inspector.preview_failed': "Ambang {cut}: {problem}",
    'inspector.row': "{row} daripada {rows}",
    'inspector.row_height': "{row} daripada {rows} (kira-kira {height} ke atas pada paksi)",
  },
  fr: {
    'inspector.no_base_line': "La ligne de base n'a pas pu être tracée : les photos ne montraient pas clairement où le modèle touche le plateau. Gardez la base dans le cadre, devant le fond.",
    'inspector.base_line': "La ligne cyan est l'endroit où le modèle touche le plateau, tel que le voit la caméra étalonnée : elle doit suivre le bas du modèle sur chaque photo.",
    'inspector.cut': "Cette photo a été séparée au seuil de luminosité {cut}. Déplacez le curseur pour prévisualiser un autre seuil.",
    'inspector.cut_shaded': "Cette photo a été séparée au seuil de luminosité {cut} (bords ombrés jusqu'à {low}). Déplacez le curseur pour prévisualiser un autre seuil.",
    'inspector.preview': "Seuil {cut} : le contour couvre {change} % de la surface utilisée.",
    'inspector.preview_edge': "Seuil {cut} : le contour couvre {change} % de la surface utilisée ; il touche le bord de la photo.",
    'inspector.preview_failed': "Seuil {cut} : {problem}",
    'inspector.row': "{row} sur {rows}",
    'inspector.row_height': "{row} sur {rows} (environ {height} de haut à l'axe)",
  },
  es: {
    'inspector.no_base_line': "No se pudo trazar la línea de base: las fotos no mostraban con claridad dónde toca el modelo la plataforma. Mantenga la base a la vista, delante del fondo.",
    'inspector.base_line': "La línea cian es donde el modelo toca la plataforma, tal como la ve la cámara calibrada: debe seguir la parte inferior del modelo en cada foto.",
    'inspector.cut': "Esta foto se separó con el umbral de brillo {cut}. Mueva el control para previsualizar otro umbral.",
    'inspector.cut_shaded': "Esta foto se separó con el umbral de brillo {cut} (bordes en sombra hasta {low}). Mueva el control para previsualizar otro umbral.",
    'inspector.preview': "Umbral {cut}: el contorno cubre un {change} % del área usada.",
    'inspector.preview_edge': "Umbral {cut}: el contorno cubre un {change} % del área usada; toca el borde de la foto.",
    'inspector.preview_failed': "Umbral {cut}: {problem}",
    'inspector.row': "{row} de {rows}",
    'inspector.row_height': "{row} de {rows} (unos {height} de altura en el eje)",
  },
};
export default section;
