package macs.ofai.learning.io.eventCharacteriser;

import java.io.IOException;
import java.util.List;
import java.util.Set;

import macs.ofai.learning.characterisation.CategoricalPrototype;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NumericPrototype;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.characterisation.TrajectoryPrototype;
import macs.ofai.learning.io.xml.XmlOutput;

/**
 * Stores a {@link PrototypeEventCharacteriser} (spec 2.3) as the content of
 * {@code <EventCharacteriser class="macs.ofai.learning.characterisation.PrototypeEventCharacteriser">}:
 * <pre>{@code
 * <Resolution>32</Resolution>
 * <Notes><Note>partition 2 has no member TrajectorySet: not characterised</Note></Notes>
 * <Provenance>…</Provenance>                          (absent before anything was characterised)
 * <Prototypes>
 *   <NumericPrototype partition="0" channel="Channel A" part="POST" type="java.lang.Double" n="2">
 *     <Component name="value"><Mean>0.0 0.5 …</Mean><Spread>0.0 0.1 …</Spread></Component>
 *   </NumericPrototype>
 *   <CategoricalPrototype partition="0" channel="Index Channel" part="POST"
 *                         type="macs.ofai.learning.data.types.Index" n="2">
 *     <Point><Mode>1</Mode><Frequency>1.0</Frequency></Point> …
 *   </CategoricalPrototype>
 * </Prototypes>
 * <CueModel …>…</CueModel>        (characterised on CUE channels: the cue events, see CueModelXml)
 * }</pre>
 * Read back by {@link PrototypeEventCharacteriserReader}.
 */
public final class PrototypeEventCharacteriserWriter implements EventCharacteriserWriter {

    @Override
    public Set<Class<? extends EventCharacteriser>> getHandledClasses() {
        return Set.of(PrototypeEventCharacteriser.class);
    }

    @Override
    public void write(EventCharacteriser object, XmlOutput out) throws IOException {
        PrototypeEventCharacteriser c = (PrototypeEventCharacteriser) object;
        out.element("Resolution", c.getResolution());
        CharacteriserXml.writeNotes(c.getNotes(), out);
        if (!c.isCharacterised()) {
            return;
        }
        CharacteriserXml.writeProvenance(c.getProvenance(), out);
        out.start("Prototypes");
        for (TrajectoryPrototype p : c.getPrototypes()) {
            switch (p) {
                case NumericPrototype n -> {
                    start(out, "NumericPrototype", p);
                    List<String> components = n.components();
                    for (int k = 0; k < components.size(); k++) {
                        out.start("Component").attribute("name", components.get(k));
                        CharacteriserXml.writeDoubles("Mean", n.mean(k), out);
                        CharacteriserXml.writeDoubles("Spread", n.spread(k), out);
                        out.end();
                    }
                    out.end();
                }
                case CategoricalPrototype cat -> {
                    start(out, "CategoricalPrototype", p);
                    String[] mode = cat.mode();
                    double[] frequency = cat.frequency();
                    for (int k = 0; k < mode.length; k++) {
                        out.start("Point");
                        out.element("Mode", mode[k]);
                        out.element("Frequency", frequency[k]);
                        out.end();
                    }
                    out.end();
                }
            }
        }
        out.end();
        if (c.getCueModel().isPresent()) {
            CueModelXml.write(c.getCueModel().get(), out);
        }
    }

    private static void start(XmlOutput out, String element, TrajectoryPrototype p) throws IOException {
        out.start(element).attribute("partition", Integer.toString(p.partition())).attribute("channel", p.channel())
                .attribute("part", p.part().name()).attribute("type", p.dataType())
                .attribute("n", Integer.toString(p.n()));
    }
}
