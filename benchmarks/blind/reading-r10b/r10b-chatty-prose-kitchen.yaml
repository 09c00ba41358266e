name: r10b-chatty-prose-kitchen
batch: "reading-r10b"
style: "chatty-prose"
description: >
  Oh, the kitchen table this morning was quite a sight, honestly. My sister
  turned up at half seven because her boiler has packed in again, bless her,
  so her big blue teapot is sitting right in the middle, still warm I think.
  She brought her own mug too, the one with the sunflowers all over it, and
  mine is the plain white one with the chip on the handle that I keep meaning
  to throw out and never do. There's a plate with two slices of toast on it
  that nobody finished, poor things, and just to the right of that a jar of
  marmalade with the lid only half screwed on. Dad has left his reading
  glasses sitting on top of the newspaper, as he always does, over on the
  left near the edge. Oh, and there's one banana at the back going a bit
  brown, which I'll probably turn into banana bread later if I can be
  bothered.
requests:
  - text: could you grab my sister's mug for me
    targets: [mug-1]
  - text: pass me a mug
    targets: [mug-1, mug-2]
  - text: I'd like to read the paper
    targets: [newspaper-1]
  - text: a bit of toast, please
    targets: [toast-1, toast-2]
  - text: the marmalade
    targets: [jar-1]
  - text: is there any fruit
    targets: [banana-1]
objects:
  - id: teapot-1
    category: teapot
    position: [0.0, 0.45, 0.09]
    color: blue
    size: big
    state: warm
  - id: mug-1
    category: mug
    position: [0.2, 0.3, 0.05]
    pattern: sunflowers
    owner: sister
  - id: mug-2
    category: mug
    position: [-0.15, 0.3, 0.05]
    color: white
    state: chipped
  - id: plate-1
    category: plate
    position: [0.15, 0.15, 0.01]
  - id: toast-1
    category: toast
    position: [0.12, 0.15, 0.025]
    rests_on: plate-1
  - id: toast-2
    category: toast
    position: [0.18, 0.15, 0.025]
    rests_on: plate-1
  - id: jar-1
    category: jar
    position: [0.35, 0.15, 0.05]
    contents: marmalade
  - id: newspaper-1
    category: newspaper
    position: [-0.4, 0.12, 0.005]
  - id: glasses-1
    category: reading glasses
    position: [-0.4, 0.12, 0.02]
    rests_on: newspaper-1
    owner: dad
  - id: banana-1
    category: banana
    position: [0.05, 0.75, 0.02]
    state: going brown
