// Installing the app (the hosted edition, where the browser offers it) and
// the one-file edition's note on running it from a USB stick.
import type { Section } from '../index.js';

const section: Section = {
  en: {
    'install.button': 'Install tomolimb',
    'install.manifest_name': 'tomolimb: limb model from turntable photos',
    'install.manifest_description': 'Turntable photos of a residual-limb model to a measured 3D model and STL, on this device, offline.',
    'install.help': 'Adds tomolimb to this computer’s apps: it then opens in its own window, also without internet.',
    'install.done': 'tomolimb is installed: open it from your apps, also without internet.',
    'install.usb': 'This one-file edition works from a USB stick and without internet. Copy the file tomolimb.html to the stick or to the computer, then double-click it, or open it in the browser with Ctrl+O (File > Open).',
  },
  ms: {
    'install.button': 'Pasang tomolimb',
    'install.manifest_name': 'tomolimb: model anggota daripada foto meja putar',
    'install.manifest_description': 'Foto meja putar model anggota baki menjadi model 3D yang diukur dan STL, pada peranti ini, tanpa internet.',
    'install.help': 'Menambah tomolimb pada aplikasi komputer ini: ia akan dibuka dalam tetingkapnya sendiri, juga tanpa internet.',
    'install.done': 'tomolimb telah dipasang: bukanya daripada senarai aplikasi anda, juga tanpa internet.',
    'install.usb': 'Edisi satu fail ini boleh digunakan dari pemacu USB dan tanpa internet. Salin fail tomolimb.html ke pemacu USB atau ke komputer, kemudian klik dua kali padanya, atau bukanya dalam pelayar dengan Ctrl+O (Fail > Buka).',
  },
  fr: {
    'install.button': 'Installer tomolimb',
    'install.manifest_name': 'tomolimb : modèle de membre à partir de photos sur plateau tournant',
    'install.manifest_description': 'Des photos d’un modèle de membre résiduel sur plateau tournant à un modèle 3D mesuré et un STL, sur cet appareil, hors ligne.',
    'install.help': 'Ajoute tomolimb aux applications de cet ordinateur : il s’ouvre alors dans sa propre fenêtre, même sans internet.',
    'install.done': 'tomolimb est installé : ouvrez-le depuis vos applications, même sans internet.',
    'install.usb': 'Cette édition en un seul fichier fonctionne depuis une clé USB et sans internet. Copiez le fichier tomolimb.html sur la clé ou sur l’ordinateur, puis double-cliquez dessus, ou ouvrez-le dans le navigateur avec Ctrl+O (Fichier > Ouvrir).',
  },
  es: {
    'install.button': 'Instalar tomolimb',
    'install.manifest_name': 'tomolimb: modelo del miembro a partir de fotos en plataforma giratoria',
    'install.manifest_description': 'De fotos de un modelo de muñón en plataforma giratoria a un modelo 3D medido y un STL, en este dispositivo, sin conexión.',
    'install.help': 'Añade tomolimb a las aplicaciones de este ordenador: se abrirá en su propia ventana, también sin internet.',
    'install.done': 'tomolimb está instalado: ábralo desde sus aplicaciones, también sin internet.',
    'install.usb': 'Esta edición de un solo archivo funciona desde una memoria USB y sin internet. Copie el archivo tomolimb.html a la memoria o al ordenador y haga doble clic en él, o ábralo en el navegador con Ctrl+O (Archivo > Abrir).',
  },
};
export default section;
