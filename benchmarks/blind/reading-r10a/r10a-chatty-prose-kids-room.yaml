name: r10a-chatty-prose-kids-room
batch: "reading-r10a"
style: "chatty-prose"
description: >
  You'll have to forgive the mess on Lily's little desk; she's seven and has very firm ideas
  about where things live, and heaven help you if you tidy. Her grey stuffed rabbit with the
  floppy ears is sitting right in the middle. That's Mr Buttons, he goes everywhere with her,
  so whatever else happens he must not go missing. To his left are three library books we
  really have to take back by Thursday: one about dinosaurs, one about space, and a picture
  book about a bear that we've read roughly four hundred times. The box of crayons is open
  at the front, most of them snapped in half, naturally. At the back there's a plastic cup
  of apple juice from this morning that I keep meaning to rinse, a hairbrush she pretends
  not to see over on the right, and her moon-shaped night light plugged in at the back right
  corner. The jigsaw box is under the desk, not on it, so ignore that.
requests:
  - text: the dinosaur book
    targets: [book-1]
  - text: one of the library books
    targets: [book-1, book-2, book-3]
  - text: can you fetch Mr Buttons
    targets: [rabbit-1]
  - text: the cup with the juice in it
    targets: [cup-1]
  - text: the night light
    targets: [light-1]
  - text: pass me the jigsaw box
    targets: []
objects:
  - id: rabbit-1
    category: stuffed rabbit
    position: [0.0, 0.4, 0.1]
    color: grey
    ears: floppy
    name: mr buttons
  - id: book-1
    category: book
    position: [-0.35, 0.35, 0.01]
    kind: library book
    topic: dinosaurs
  - id: book-2
    category: book
    position: [-0.4, 0.48, 0.01]
    kind: library book
    topic: space
  - id: book-3
    category: book
    position: [-0.3, 0.58, 0.01]
    kind: picture book
    topic: bear
  - id: box-1
    category: box
    position: [0.0, 0.15, 0.02]
    contents: crayons
    state: open
  - id: cup-1
    category: cup
    position: [0.1, 0.65, 0.05]
    material: plastic
    contents: apple juice
  - id: hairbrush-1
    category: hairbrush
    position: [0.32, 0.35, 0.02]
  - id: light-1
    category: night light
    position: [0.45, 0.7, 0.05]
    shape: moon
