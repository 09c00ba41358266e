name: "g2-office-afternoon-snacks"
batch: "grounding-r2"
description: "It's 3pm at the office and my desk has: a can of Red Bull, a can of Diet Coke, a can of lime La Croix sparkling water, a bottle of Snapple peach iced tea, a banana going brown, a keyboard, a wireless mouse, an almond and apricot Kind bar, a bag of M&M's and a bag of Doritos."
requests:
  - text: "something fizzy"
    kind: "property"
    targets: ["redbull-1", "dietcoke-1", "lacroix-1"]
  - text: "I'm so tired I could fall asleep at my desk"
    kind: "need"
    targets: ["redbull-1", "dietcoke-1"]
    why: "Snapple tea has a little caffeine but few would reach for it to wake up"
  - text: "something salty to snack on"
    kind: "combined"
    targets: ["doritos-1"]
  - text: "a snack, anything but chocolate"
    kind: "negation"
    targets: ["doritos-1", "kind-1", "banana-1"]
  - text: "toss me the La Croix"
    kind: "brand"
    targets: ["lacroix-1"]
  - text: "got a Coke Zero?"
    kind: "brand"
    targets: []
    why: "Diet Coke is a different product from Coke Zero"
objects:
  - id: "redbull-1"
    category: "can"
    position: [-0.45, 0.4, 0.07]
    brand: "red bull"
    contents: "energy drink"
  - id: "dietcoke-1"
    category: "can"
    position: [-0.35, 0.4, 0.06]
    brand: "diet coke"
    contents: "cola"
  - id: "lacroix-1"
    category: "can"
    position: [-0.25, 0.4, 0.06]
    brand: "la croix"
    flavor: "lime"
    contents: "sparkling water"
  - id: "snapple-1"
    category: "bottle"
    position: [-0.12, 0.45, 0.1]
    brand: "snapple"
    flavor: "peach"
    contents: "iced tea"
  - id: "banana-1"
    category: "banana"
    position: [0.1, 0.55, 0.02]
    state: "overripe"
    color: "brown"
  - id: "keyboard-1"
    category: "keyboard"
    position: [0.0, 0.2, 0.01]
  - id: "mouse-1"
    category: "mouse"
    position: [0.2, 0.22, 0.02]
    kind: "wireless"
  - id: "kind-1"
    category: "snack bar"
    position: [0.32, 0.25, 0.01]
    brand: "kind"
    flavor: "almond and apricot"
  - id: "mms-1"
    category: "bag"
    position: [0.45, 0.25, 0.03]
    brand: "m&m's"
    contents: "chocolate candy"
  - id: "doritos-1"
    category: "bag"
    position: [0.4, 0.48, 0.08]
    brand: "doritos"
