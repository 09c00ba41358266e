name: r5a-chatty-prose-vet
batch: "reading-r5a"
style: "chatty-prose"
description: >
  I'm at the front desk at the vet's waiting for them to call Biscuit in, and
  believe me I've had plenty of time to stare at this counter. Right at the
  front there's a clipboard with the sign-in sheet, and a pen that used to be
  on a little chain, except the chain snapped ages ago by the look of it, so
  now it's just lying next to the clipboard. Someone's left two leashes on the
  counter, a red one and a faded blue one, and I bet their owners are going to
  be very confused later. There's a big box of dog treats that the
  receptionist keeps dishing out, which Biscuit clocked the second we walked
  in. Next to it is a pump bottle of hand sanitizer, nearly empty. And my
  favourite bit: a chewed-up tennis ball that apparently belongs to the clinic
  cat, who is asleep on the windowsill pretending none of us exist.
requests:
  - text: the red leash
    targets: [leash-1]
  - text: can I have a leash
    targets: [leash-1, leash-2]
  - text: pass me the ball
    targets: [ball-1]
  - text: the dog treats please
    targets: [box-1]
  - text: hand sanitizer
    targets: [bottle-1]
  - text: the clipboard
    targets: [clipboard-1]
  - text: I need a pen to sign in
    targets: [pen-1]
objects:
  - {id: clipboard-1, category: clipboard, position: [-0.20, 0.12, 0.01]}
  - {id: pen-1, category: pen, position: [-0.05, 0.12, 0.005]}
  - {id: leash-1, category: leash, position: [0.20, 0.30, 0.01], color: red}
  - {id: leash-2, category: leash, position: [0.32, 0.30, 0.01], color: blue, state: faded}
  - {id: box-1, category: box, position: [-0.35, 0.45, 0.06], contents: dog treats}
  - {id: bottle-1, category: bottle, position: [-0.20, 0.45, 0.08], contents: hand sanitizer, state: nearly empty, kind: pump}
  - {id: ball-1, category: tennis ball, position: [0.40, 0.50, 0.035], state: chewed}
