name: r11a-non-native-office
batch: "reading-r11a"
style: "non-native"
description: >
  On the desk there is one laptop of silver colour, it is open. Left from laptop are
  staying two cups, the white one is with coffee, the other one is empty and have a
  crack. Behind of laptop I put the documents in green folder. Also there is one
  stapler and one box with paper clips, both near to the lamp. The lamp is black and
  is on the right. Mobile phone is lying in front of laptop with screen to down.
requests:
  - text: "the cup with the coffee"
    targets: [cup-1]
  - text: "a cup"
    targets: [cup-1, cup-2]
  - text: "the cracked cup"
    targets: [cup-2]
  - text: "the green folder"
    targets: [folder-1]
  - text: "some paper clips"
    targets: [box-1]
  - text: "my phone"
    targets: [phone-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.4, 0.01]
    color: silver
    state: open
  - id: cup-1
    category: cup
    position: [-0.4, 0.38, 0.05]
    color: white
    contents: coffee
  - id: cup-2
    category: cup
    position: [-0.45, 0.22, 0.05]
    state: empty
    condition: cracked
  - id: folder-1
    category: folder
    position: [0.0, 0.7, 0.01]
    color: green
    contents: documents
  - id: stapler-1
    category: stapler
    position: [0.4, 0.5, 0.03]
  - id: box-1
    category: box
    position: [0.38, 0.38, 0.02]
    contents: paper clips
  - id: lamp-1
    category: lamp
    position: [0.52, 0.6, 0.2]
    color: black
  - id: phone-1
    category: phone
    position: [0.0, 0.12, 0.005]
    state: face down
