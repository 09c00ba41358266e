name: r4b-chatty-prose-craft
batch: "reading-r4b"
style: "chatty-prose"
description: >
  So this is the craft table in the spare room, which my daughter and I have more or
  less taken over since she decided to make birthday cards for the entire family
  (she's very ambitious, we're on card nine of about twenty). On the left there's a
  jam jar stuffed with felt tips, and next to it a glue stick with its lid missing,
  which drives me up the wall because it'll dry out. The big scissors with the
  orange handles are mine and the little kid-safe pair with green handles is hers;
  they're both lying near the front edge. Towards the back there's a stack of the
  finished cards, no wait, she put them away in the shoebox, so it's just the
  shoebox back there now. There's also a roll of washi tape with tiny strawberries
  on it that she absolutely adores, and a tub of gold glitter that I keep hiding and
  she keeps finding. Oh, and a mug of cold tea I forgot about, as usual.
requests:
  - text: pass me the big scissors
    targets: [scissors-1]
  - text: her scissors, the kids' ones
    targets: [scissors-2]
  - text: scissors please
    targets: [scissors-1, scissors-2]
  - text: the glitter
    targets: [tub-1]
  - text: the strawberry tape
    targets: [tape-1]
  - text: the box with the cards in
    targets: [box-1]
  - text: can you find me a paintbrush
    targets: []
objects:
  - {id: jar-1, category: jar, kind: jam jar, contents: felt tips, position: [-0.45, 0.40, 0.07]}
  - {id: glue-stick-1, category: glue stick, state: lid missing, position: [-0.30, 0.35, 0.02]}
  - {id: scissors-1, category: scissors, size: 2, color: orange, position: [0.05, 0.15, 0.01]}
  - {id: scissors-2, category: scissors, size: 1, color: green, kind: kid-safe, position: [0.25, 0.15, 0.01]}
  - {id: box-1, category: shoebox, contents: cards, position: [0.10, 0.65, 0.06]}
  - {id: tape-1, category: washi tape, pattern: strawberries, position: [0.35, 0.45, 0.02]}
  - {id: tub-1, category: tub, contents: glitter, color: gold, position: [0.45, 0.55, 0.03]}
  - {id: mug-1, category: mug, contents: cold tea, position: [-0.15, 0.60, 0.05]}
