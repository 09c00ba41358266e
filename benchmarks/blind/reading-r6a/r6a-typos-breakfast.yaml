name: r6a-typos-breakfast
batch: "reading-r6a"
style: "typos"
description: >
  On teh kitchen table rigth now: a bowl of cerael with the spoon stil in it, two glases of orange
  juce (one full, the other one empyt). The toaster is at the back with a peice of toast stuck in
  it. Jar of penaut butter with the lid off and the butter knfie next to it. my phnoe is under the
  newpaper somwhere on the left.
requests:
  - text: "the full glass"
    targets: [glass-1]
  - text: "a glass"
    targets: [glass-1, glass-2]
  - text: "my phone"
    targets: [phone-1]
  - text: "the toast"
    targets: [toast-1]
  - text: "the peanut butter"
    targets: [jar-1]
  - text: "the spoon"
    targets: [spoon-1]
objects:
  - id: bowl-1
    category: bowl
    position: [-0.15, 0.25, 0.04]
    contents: cereal
  - id: spoon-1
    category: spoon
    position: [-0.14, 0.25, 0.06]
    in: bowl-1
  - id: glass-1
    category: glass
    position: [0.1, 0.3, 0.07]
    contents: orange juice
    state: full
  - id: glass-2
    category: glass
    position: [0.2, 0.3, 0.07]
    state: empty
  - id: toaster-1
    category: toaster
    position: [0.0, 0.7, 0.1]
  - id: toast-1
    category: toast
    position: [0.0, 0.7, 0.15]
    in: toaster-1
  - id: jar-1
    category: jar
    position: [0.35, 0.45, 0.06]
    contents: peanut butter
    state: lid off
  - id: knife-1
    category: butter knife
    position: [0.43, 0.45, 0.005]
  - id: phone-1
    category: phone
    position: [-0.35, 0.5, 0.005]
  - id: newspaper-1
    category: newspaper
    position: [-0.35, 0.5, 0.015]
    rests_on: phone-1
