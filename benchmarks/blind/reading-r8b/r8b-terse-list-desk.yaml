name: r8b-terse-list-desk
batch: "reading-r8b"
style: "terse-list"
description: >
  laptop, two blue pens, stapler, notepad, mug of coffee, phone, charger
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: the coffee please
    targets: [mug-1]
  - text: pass me the scissors
    targets: []
  - text: where's my phone, grab it for me
    targets: [phone-1]
  - text: something to write on
    targets: [notepad-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.45, 0.01]
  - id: pen-1
    category: pen
    color: blue
    position: [0.32, 0.22, 0.005]
  - id: pen-2
    category: pen
    color: blue
    position: [0.36, 0.24, 0.005]
  - id: stapler-1
    category: stapler
    position: [-0.42, 0.5, 0.03]
  - id: notepad-1
    category: notepad
    position: [0.3, 0.4, 0.005]
  - id: mug-1
    category: mug
    contents: coffee
    position: [-0.3, 0.25, 0.05]
  - id: phone-1
    category: phone
    position: [0.18, 0.12, 0.005]
  - id: charger-1
    category: charger
    position: [0.45, 0.6, 0.01]
