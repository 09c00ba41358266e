name: r11b-operator-notes-office
batch: "reading-r11b"
style: "operator-notes"
description: >
  Desk 14, width 1.6 m. Monitor centred at back. Keyboard directly in front of monitor.
  Mouse on a mouse pad, 15 cm right of keyboard. Left of keyboard: 2 A4 notebooks, closed,
  green on top of grey. Back right corner: desk phone. Front right edge: white ceramic mug,
  empty. Back left: potted succulent. Between keyboard and front edge: black USB stick.
requests:
  - text: the green notebook
    targets: [notebook-2]
  - text: one of the notebooks
    targets: [notebook-1, notebook-2]
  - text: the grey notebook
    targets: [notebook-1]
  - text: the mouse pad
    targets: [pad-1]
  - text: bring me the mug
    targets: [mug-1]
  - text: the USB stick
    targets: [usb-1]
objects:
  - {id: monitor-1, category: monitor, position: [0.0, 0.6, 0.25]}
  - {id: keyboard-1, category: keyboard, position: [0.0, 0.3, 0.015]}
  - {id: pad-1, category: mouse pad, position: [0.38, 0.3, 0.002]}
  - {id: mouse-1, category: mouse, position: [0.38, 0.3, 0.02], rests_on: pad-1}
  - {id: notebook-1, category: notebook, position: [-0.45, 0.3, 0.006], color: grey, format: a4, state: closed}
  - {id: notebook-2, category: notebook, position: [-0.45, 0.3, 0.018], rests_on: notebook-1, color: green, format: a4, state: closed}
  - {id: phone-1, category: phone, position: [0.7, 0.6, 0.04], kind: desk phone}
  - {id: mug-1, category: mug, position: [0.65, 0.06, 0.05], color: white, material: ceramic, state: empty}
  - {id: plant-1, category: plant, position: [-0.7, 0.6, 0.08], kind: succulent, state: potted}
  - {id: usb-1, category: usb stick, position: [0.0, 0.1, 0.005], color: black}
