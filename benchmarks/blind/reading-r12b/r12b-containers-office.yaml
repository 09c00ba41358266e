name: r12b-containers-office
batch: "reading-r12b"
style: "containers"
description: >
  Office desk. The desk organiser tray holds three pens and a USB stick. A mug
  full of pencils. An envelope with a spare key inside it. My lunch box, closed,
  with a sandwich and an apple in it, and a water bottle next to that.
requests:
  - text: the key
    targets: [key-1]
  - text: a pen
    targets: [pen-1, pen-2, pen-3]
  - text: my sandwich
    targets: [sandwich-1]
  - text: can you find the USB stick
    targets: [usb-1]
  - text: a pencil
    targets: [mug-1]
  - text: the stapler
    targets: []
objects:
  - id: tray-1
    category: organiser tray
    position: [-0.35, 0.45, 0.02]
  - id: pen-1
    category: pen
    position: [-0.4, 0.45, 0.015]
    in: tray-1
  - id: pen-2
    category: pen
    position: [-0.37, 0.45, 0.015]
    in: tray-1
  - id: pen-3
    category: pen
    position: [-0.34, 0.45, 0.015]
    in: tray-1
  - id: usb-1
    category: usb stick
    position: [-0.3, 0.44, 0.012]
    in: tray-1
  - id: mug-1
    category: mug
    position: [-0.1, 0.6, 0.05]
    contents: pencils
    state: full
  - id: envelope-1
    category: envelope
    position: [0.1, 0.2, 0.003]
  - id: key-1
    category: key
    position: [0.1, 0.2, 0.004]
    in: envelope-1
    kind: spare
  - id: lunchbox-1
    category: lunch box
    position: [0.35, 0.4, 0.04]
    state: closed
  - id: sandwich-1
    category: sandwich
    position: [0.33, 0.4, 0.03]
    in: lunchbox-1
  - id: apple-1
    category: apple
    position: [0.38, 0.4, 0.04]
    in: lunchbox-1
  - id: bottle-1
    category: water bottle
    position: [0.52, 0.45, 0.11]
