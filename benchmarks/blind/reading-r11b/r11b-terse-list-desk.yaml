name: r11b-terse-list-desk
batch: "reading-r11b"
style: "terse-list"
description: >
  laptop, mouse, two pens (one red, one black), blue stapler, mug half full of coffee, phone charger, notepad
requests:
  - text: hand me a pen
    targets: [pen-1, pen-2]
  - text: the red pen please
    targets: [pen-1]
  - text: can I have my coffee
    targets: [mug-1]
  - text: pass the stapler
    targets: [stapler-1]
  - text: I need something to write on
    targets: [notepad-1]
objects:
  - {id: laptop-1, category: laptop, position: [0.0, 0.38, 0.01]}
  - {id: mouse-1, category: mouse, position: [0.32, 0.3, 0.02]}
  - {id: pen-1, category: pen, position: [-0.3, 0.15, 0.005], color: red}
  - {id: pen-2, category: pen, position: [-0.26, 0.13, 0.005], color: black}
  - {id: stapler-1, category: stapler, position: [-0.45, 0.4, 0.03], color: blue}
  - {id: mug-1, category: mug, position: [0.45, 0.2, 0.05], contents: coffee, state: half full}
  - {id: charger-1, category: phone charger, position: [0.5, 0.55, 0.01]}
  - {id: notepad-1, category: notepad, position: [-0.15, 0.2, 0.005]}
