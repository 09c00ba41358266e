name: r13a-chatty-prose-craft
batch: "reading-r13a"
style: "chatty-prose"
description: >
  Right, so the craft table in the back room - I say craft table, it's really
  the old kitchen table we dragged in there when we finally got a new one. Lily
  and I were making birthday cards for her gran yesterday afternoon and we left
  everything out, I'm afraid, because tea was ready and then it was bath time and
  you know how it goes. There's a jam jar of murky water with two paintbrushes
  standing in it, one thick and one thin. The paint palette is next to that, with
  all the colours mixed into brown as always. She had three tubes of glitter on
  the go, gold, silver and a very pink one, and the pink one's lid is off so be
  careful or it'll be everywhere. The glue stick is somewhere near the front, and
  her little green-handled scissors are lying on top of the finished card, which
  I'm rather proud of actually. Oh, and there's a roll of sticky tape she keeps
  nicking from my desk drawer.
requests:
  - text: "the thin brush"
    targets: [brush-2]
  - text: "can you get me a paintbrush"
    targets: [brush-1, brush-2]
  - text: "the gold glitter"
    targets: [tube-1]
  - text: "some glitter"
    targets: [tube-1, tube-2, tube-3]
  - text: "bring me the card Lily made"
    targets: [card-1]
  - text: "scissors please"
    targets: [scissors-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.30, 0.50, 0.06]
    kind: jam jar
    contents: water
    state: murky
  - id: brush-1
    category: paintbrush
    position: [-0.31, 0.50, 0.12]
    in: jar-1
    thickness: thick
  - id: brush-2
    category: paintbrush
    position: [-0.29, 0.51, 0.12]
    in: jar-1
    thickness: thin
  - id: palette-1
    category: palette
    position: [-0.10, 0.50, 0.01]
  - id: tube-1
    category: tube
    position: [0.20, 0.45, 0.015]
    contents: glitter
    color: gold
  - id: tube-2
    category: tube
    position: [0.25, 0.45, 0.015]
    contents: glitter
    color: silver
  - id: tube-3
    category: tube
    position: [0.30, 0.45, 0.015]
    contents: glitter
    color: pink
    state: open
  - id: glue-stick-1
    category: glue stick
    position: [0.05, 0.12, 0.015]
  - id: card-1
    category: card
    position: [-0.15, 0.25, 0.005]
    state: finished
  - id: scissors-1
    category: scissors
    position: [-0.15, 0.25, 0.02]
    rests_on: card-1
    color: green
  - id: tape-1
    category: tape
    position: [0.40, 0.25, 0.02]
    kind: sticky tape
