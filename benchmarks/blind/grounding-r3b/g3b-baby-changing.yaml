name: "g3b-baby-changing"
batch: "grounding-r3b"
description: >
  A baby changing table in a nursery, halfway through a nappy change, with a
  freshly warmed bottle of formula waiting at the side.
requests:
  - text: "hand me something to wipe his bum with, quick quick"
    kind: "use"
    targets: ["wipes"]
  - text: "Desitin, please, he's all red"
    kind: "brand"
    targets: ["cream"]
  - text: "the dummy or the rattle, he's getting fussy"
    kind: "alternative"
    targets: ["pacifier", "rattle"]
  - text: "a toy that makes a noise"
    kind: "combined"
    targets: ["rattle"]
  - text: "a onesie, but not the dirty one obviously"
    kind: "negation"
    targets: ["onesie1"]
  - text: "pass me that bottle I just warmed up"
    kind: "reference"
    targets: ["milk"]
objects:
  - id: "pad"
    category: "changing pad"
    position: [0.00, 0.35, 0.02]
  - id: "wipes"
    category: "pack"
    brand: "pampers"
    contents: "baby wipes"
    position: [-0.35, 0.30, 0.03]
  - id: "diapers"
    category: "pack"
    brand: "huggies"
    contents: "nappies"
    position: [-0.38, 0.55, 0.10]
  - id: "cream"
    category: "tube"
    brand: "desitin"
    contents: "nappy cream"
    position: [-0.25, 0.45, 0.02]
  - id: "lotion"
    category: "bottle"
    brand: "johnson's"
    contents: "baby lotion"
    position: [-0.20, 0.58, 0.08]
  - id: "pacifier"
    category: "pacifier"
    color: "blue"
    position: [0.25, 0.25, 0.01]
  - id: "onesie1"
    category: "onesie"
    color: "white"
    state: "clean"
    position: [0.30, 0.50, 0.02]
  - id: "onesie2"
    category: "onesie"
    color: "white"
    state: "dirty"
    position: [0.38, 0.20, 0.02]
  - id: "burpcloth"
    category: "burp cloth"
    position: [0.20, 0.60, 0.01]
  - id: "rattle"
    category: "rattle"
    color: "yellow"
    position: [0.15, 0.18, 0.02]
  - id: "milk"
    category: "baby bottle"
    contents: "formula"
    state: "warm"
    position: [0.38, 0.40, 0.08]
