name: "r3b-digits-cupcakes"
style: "digits"
batch: "reading-r3b"
description: >
  Order #48 for pickup at 3pm: 16 cupcakes on 2 trays. Left tray: 8 cupcakes,
  5 chocolate + 3 vanilla (the 3 vanilla have sprinkles). Right tray: 8
  strawberry. Also 1 box of birthday candles at the back and 1 cake knife at
  the front.
requests:
  - text: "a vanilla cupcake"
    targets: ["cc-6", "cc-7", "cc-8"]
  - text: "one of the strawberry ones"
    targets: ["cc-9", "cc-10", "cc-11", "cc-12", "cc-13", "cc-14", "cc-15", "cc-16"]
  - text: "the candles"
    targets: ["box-1"]
  - text: "a chocolate cupcake"
    targets: ["cc-1", "cc-2", "cc-3", "cc-4", "cc-5"]
  - text: "the right tray"
    targets: ["tray-2"]
objects:
  - id: "tray-1"
    category: "tray"
    position: [-0.25, 0.4, 0.01]
  - id: "tray-2"
    category: "tray"
    position: [0.25, 0.4, 0.01]
  - id: "cc-1"
    category: "cupcake"
    position: [-0.37, 0.36, 0.045]
    rests_on: "tray-1"
    flavor: "chocolate"
  - id: "cc-2"
    category: "cupcake"
    position: [-0.29, 0.36, 0.045]
    rests_on: "tray-1"
    flavor: "chocolate"
  - id: "cc-3"
    category: "cupcake"
    position: [-0.21, 0.36, 0.045]
    rests_on: "tray-1"
    flavor: "chocolate"
  - id: "cc-4"
    category: "cupcake"
    position: [-0.13, 0.36, 0.045]
    rests_on: "tray-1"
    flavor: "chocolate"
  - id: "cc-5"
    category: "cupcake"
    position: [-0.37, 0.44, 0.045]
    rests_on: "tray-1"
    flavor: "chocolate"
  - id: "cc-6"
    category: "cupcake"
    position: [-0.29, 0.44, 0.045]
    rests_on: "tray-1"
    flavor: "vanilla"
    pattern: "sprinkles"
  - id: "cc-7"
    category: "cupcake"
    position: [-0.21, 0.44, 0.045]
    rests_on: "tray-1"
    flavor: "vanilla"
    pattern: "sprinkles"
  - id: "cc-8"
    category: "cupcake"
    position: [-0.13, 0.44, 0.045]
    rests_on: "tray-1"
    flavor: "vanilla"
    pattern: "sprinkles"
  - id: "cc-9"
    category: "cupcake"
    position: [0.13, 0.36, 0.045]
    rests_on: "tray-2"
    flavor: "strawberry"
  - id: "cc-10"
    category: "cupcake"
    position: [0.21, 0.36, 0.045]
    rests_on: "tray-2"
    flavor: "strawberry"
  - id: "cc-11"
    category: "cupcake"
    position: [0.29, 0.36, 0.045]
    rests_on: "tray-2"
    flavor: "strawberry"
  - id: "cc-12"
    category: "cupcake"
    position: [0.37, 0.36, 0.045]
    rests_on: "tray-2"
    flavor: "strawberry"
  - id: "cc-13"
    category: "cupcake"
    position: [0.13, 0.44, 0.045]
    rests_on: "tray-2"
    flavor: "strawberry"
  - id: "cc-14"
    category: "cupcake"
    position: [0.21, 0.44, 0.045]
    rests_on: "tray-2"
    flavor: "strawberry"
  - id: "cc-15"
    category: "cupcake"
    position: [0.29, 0.44, 0.045]
    rests_on: "tray-2"
    flavor: "strawberry"
  - id: "cc-16"
    category: "cupcake"
    position: [0.37, 0.44, 0.045]
    rests_on: "tray-2"
    flavor: "strawberry"
  - id: "box-1"
    category: "box"
    position: [0.0, 0.65, 0.02]
    contents: "birthday candles"
  - id: "knife-1"
    category: "knife"
    position: [0.0, 0.1, 0.005]
    kind: "cake"
