name: r11a-chatty-prose-craft
batch: "reading-r11a"
style: "chatty-prose"
description: >
  The craft table is where the grandkids and I spend our Wednesday afternoons, and
  right now it looks like a glitter bomb went off, which, to be fair, is more or less
  what happened. The good scissors are there, the ones with the orange handles, and
  please make sure those come back to me because everyone borrows them and then they
  just vanish into thin air. There's a glue stick with its cap off, slowly drying
  out, which drives me up the wall. Lily left her paintbrush standing in a jam jar of
  murky water, bless her, she's only five, and right beside it is a little pot of
  gold glitter that somehow still has glitter in it after all that. We've got two
  pipe cleaners left, a green one and a purple one, and a roll of masking tape that's
  about half used. Then there's the shoebox with the googly eyes in it, because you
  can't do anything in this house without googly eyes.
requests:
  - text: "the good scissors"
    targets: [scissors-1]
  - text: "Lily's paintbrush"
    targets: [brush-1]
  - text: "hand me the glitter"
    targets: [pot-1]
  - text: "a pipe cleaner"
    targets: [pipecleaner-1, pipecleaner-2]
  - text: "the purple pipe cleaner"
    targets: [pipecleaner-2]
  - text: "can I have the googly eyes"
    targets: [box-1]
  - text: "the tape"
    targets: [tape-1]
objects:
  - id: scissors-1
    category: scissors
    position: [-0.4, 0.2, 0.01]
    color: orange
  - id: gluestick-1
    category: glue stick
    position: [-0.2, 0.35, 0.01]
    state: cap off
  - id: jar-1
    category: jar
    position: [0.2, 0.5, 0.06]
    kind: jam
    contents: water
    state: murky
  - id: brush-1
    category: paintbrush
    position: [0.2, 0.5, 0.1]
    in: jar-1
    owner: lily
  - id: pot-1
    category: pot
    position: [0.3, 0.48, 0.03]
    contents: glitter
    color: gold
    size: little
  - id: pipecleaner-1
    category: pipe cleaner
    position: [0.0, 0.2, 0.003]
    color: green
  - id: pipecleaner-2
    category: pipe cleaner
    position: [0.05, 0.25, 0.003]
    color: purple
  - id: tape-1
    category: tape
    position: [0.4, 0.2, 0.025]
    kind: masking
    state: half used
  - id: box-1
    category: shoebox
    position: [-0.25, 0.65, 0.06]
    contents: googly eyes
