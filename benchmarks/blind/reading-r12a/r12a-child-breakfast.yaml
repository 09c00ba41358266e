name: r12a-child-breakfast
batch: "reading-r12a"
style: "child"
description: >
  This is the breakfast table. Mummy has her coffee in the mug with flowers on
  it. I have my bowl of cereal and the milk is already in. There is a banana
  and then two more bananas that are stuck together. The toast is on a plate,
  there are two toasts. Daddys phone is there too but Im not allowed it.
requests:
  - text: mummy's mug
    targets: [mug-1]
  - text: give me a banana
    targets: [banana-1, banana-2, banana-3]
  - text: the banana on its own
    targets: [banana-1]
  - text: a piece of toast
    targets: [toast-1, toast-2]
  - text: the plate
    targets: [plate-1]
  - text: daddy's phone
    targets: [phone-1]
objects:
  - id: mug-1
    category: mug
    position: [-0.3, 0.45, 0.05]
    pattern: flowers
    contents: coffee
  - id: bowl-1
    category: bowl
    position: [0.0, 0.15, 0.04]
    contents: cereal
  - id: banana-1
    category: banana
    position: [0.3, 0.5, 0.02]
  - id: banana-2
    category: banana
    position: [0.4, 0.55, 0.02]
    state: stuck together
  - id: banana-3
    category: banana
    position: [0.42, 0.58, 0.02]
    state: stuck together
  - id: plate-1
    category: plate
    position: [-0.05, 0.45, 0.01]
  - id: toast-1
    category: toast
    position: [-0.08, 0.45, 0.025]
    rests_on: plate-1
  - id: toast-2
    category: toast
    position: [-0.02, 0.46, 0.025]
    rests_on: plate-1
  - id: phone-1
    category: phone
    position: [0.45, 0.2, 0.005]
