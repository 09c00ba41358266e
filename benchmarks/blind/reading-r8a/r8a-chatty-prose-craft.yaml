name: r8a-chatty-prose-craft
batch: "reading-r8a"
style: "chatty-prose"
description: >
  So this is my craft table, and honestly it hasn't been tidy since about March, when I started the
  quilt for my niece's baby, who is due any day now, which is why I'm panicking a little. The
  tomato pincushion, the red one, is right at the front where I can stab it without looking. There
  are two pairs of scissors lying about: the big orange-handled ones are my good fabric scissors and
  nobody, and I mean nobody, is allowed to cut paper with them, and the small ones are for
  everything else. My tape measure is coiled up next to three spools of thread, white, navy, and a
  pale yellow that I bought by mistake and now can't get rid of. The glue gun is at the back,
  unplugged, thank goodness, because I've burned myself on it twice this week. And there's a mug of
  coffee from this morning that has gone completely cold, because of course it has.
requests:
  - text: the small scissors please
    targets: [scissors-2]
  - text: pass me a pair of scissors
    targets: [scissors-1, scissors-2]
  - text: I need the navy thread
    targets: [spool-2]
  - text: a spool of thread
    targets: [spool-1, spool-2, spool-3]
  - text: hand me the glue gun
    targets: [glue-gun-1]
  - text: my coffee
    targets: [mug-1]
objects:
  - {id: pincushion-1, category: pincushion, position: [0.00, 0.12, 0.03], color: red, kind: tomato}
  - {id: scissors-1, category: scissors, position: [-0.30, 0.30, 0.01], size: 2, color: orange, kind: fabric}
  - {id: scissors-2, category: scissors, position: [0.25, 0.25, 0.01], size: 1}
  - {id: tape-measure-1, category: tape measure, position: [-0.10, 0.40, 0.01]}
  - {id: spool-1, category: spool, position: [0.02, 0.42, 0.02], contents: thread, color: white}
  - {id: spool-2, category: spool, position: [0.07, 0.42, 0.02], contents: thread, color: navy}
  - {id: spool-3, category: spool, position: [0.12, 0.42, 0.02], contents: thread, color: pale yellow}
  - {id: glue-gun-1, category: glue gun, position: [0.10, 0.70, 0.05], state: unplugged}
  - {id: mug-1, category: mug, position: [0.40, 0.50, 0.05], contents: coffee, state: cold}
