name: "g2-office-tech-desk"
batch: "grounding-r2"
description: "Home-office desk. MacBook in the middle, webcam behind it. To the right an iPhone, AirPods in their case, a Logitech mouse and a USB-C charging cable. On the left a pair of Sony over-ear headphones, an empty coffee mug with brown stains inside, a bottle of screen cleaner and a microfiber cloth."
requests:
  - text: "my AirPods or the headphones, I've got a call in a minute"
    kind: "alternative"
    targets: ["airpods-1", "sony-1"]
  - text: "hand me the Logitech"
    kind: "brand"
    targets: ["mouse-1"]
  - text: "that mug is gross, could you hand it over so I can wash it?"
    kind: "reference"
    targets: ["mug-1"]
  - text: "something to wipe the smudges off my screen"
    kind: "use"
    targets: ["cloth-1", "cleaner-1"]
    why: "cloth and cleaner are used together"
  - text: "pass me something Apple - the phone, I mean"
    kind: "brand"
    targets: ["iphone-1"]
objects:
  - id: "macbook-1"
    category: "laptop"
    position: [0.0, 0.4, 0.01]
    brand: "apple"
    model: "macbook"
  - id: "webcam-1"
    category: "webcam"
    position: [0.0, 0.65, 0.03]
  - id: "iphone-1"
    category: "phone"
    position: [0.3, 0.22, 0.005]
    brand: "apple"
    model: "iphone"
  - id: "airpods-1"
    category: "earbuds"
    position: [0.42, 0.22, 0.02]
    brand: "apple"
    model: "airpods"
  - id: "mouse-1"
    category: "mouse"
    position: [0.25, 0.36, 0.02]
    brand: "logitech"
  - id: "cable-1"
    category: "cable"
    position: [0.32, 0.52, 0.005]
    kind: "usb-c"
  - id: "sony-1"
    category: "headphones"
    position: [-0.35, 0.42, 0.05]
    brand: "sony"
    kind: "over-ear"
  - id: "mug-1"
    category: "mug"
    position: [-0.4, 0.2, 0.05]
    state: "dirty"
    contents: "nothing"
  - id: "cleaner-1"
    category: "bottle"
    position: [-0.22, 0.2, 0.07]
    contents: "screen cleaner"
  - id: "cloth-1"
    category: "cloth"
    position: [-0.1, 0.25, 0.005]
    material: "microfiber"
