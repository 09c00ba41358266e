name: g11b-nursery-changing-table
batch: "grounding-r11b"
description: >
  A nursery changing table with a stack of two Pampers diapers, a pack of
  Huggies baby wipes, a tube of Desitin rash cream, a baby bottle of warm milk,
  a blue pacifier and a pink pacifier, a yellow rattle, a digital thermometer,
  a clean white onesie folded up, a bottle of Johnson's baby powder, a copy of
  Goodnight Moon, and the baby monitor.
requests:
  - text: "She feels a little warm to me, I want to check."
    kind: need
    targets: [thermometer-1]
  - text: "Hand me a diaper, quick."
    kind: category
    targets: [diaper-1, diaper-2]
  - text: "The rattle or the book, anything to keep him busy for a minute."
    kind: alternative
    targets: [rattle-1, book-1]
  - text: "A pacifier, not the pink one, that one hit the floor."
    kind: negation
    targets: [pacifier-1]
  - text: "Is that milk still warm? Give it here, he's fussing."
    kind: reference
    targets: [bottle-1]
  - text: "What can I clean her bottom with?"
    kind: use
    targets: [pack-1]
  - text: "Something clean and white to dress him in."
    kind: combined
    targets: [onesie-1]
  - text: "Where's the Desitin got to?"
    kind: brand
    targets: [tube-1]
objects:
  - id: diaper-1
    category: diaper
    brand: "pampers"
    position: [-0.40, 0.30, 0.01]
  - id: diaper-2
    category: diaper
    brand: "pampers"
    position: [-0.40, 0.30, 0.03]
    rests_on: diaper-1
  - id: pack-1
    category: pack
    brand: "huggies"
    contents: baby wipes
    position: [-0.25, 0.35, 0.03]
  - id: tube-1
    category: tube
    brand: "desitin"
    contents: rash cream
    position: [-0.10, 0.40, 0.02]
  - id: bottle-1
    category: baby bottle
    contents: milk
    state: warm
    position: [0.05, 0.45, 0.08]
  - id: pacifier-1
    category: pacifier
    color: blue
    position: [0.15, 0.15, 0.01]
  - id: pacifier-2
    category: pacifier
    color: pink
    position: [0.22, 0.17, 0.01]
  - id: rattle-1
    category: rattle
    color: yellow
    position: [0.30, 0.30, 0.02]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.40, 0.15, 0.01]
  - id: onesie-1
    category: onesie
    color: white
    state: clean
    position: [0.00, 0.20, 0.02]
  - id: bottle-2
    category: bottle
    brand: "johnson's"
    contents: baby powder
    position: [-0.30, 0.50, 0.08]
  - id: book-1
    category: book
    title: "Goodnight Moon"
    position: [0.35, 0.45, 0.01]
  - id: monitor-1
    category: baby monitor
    position: [0.48, 0.50, 0.06]
