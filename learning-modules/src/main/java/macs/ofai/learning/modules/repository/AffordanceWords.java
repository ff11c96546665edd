package macs.ofai.learning.modules.repository;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import macs.ofai.learning.characterisation.CategoricalPrototype;
import macs.ofai.learning.characterisation.CueModel;
import macs.ofai.learning.characterisation.CueSpace;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NumericPrototype;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.characterisation.TrajectoryPrototype;
import macs.ofai.learning.data.Part;

/**
 * An event in words a person can read, from what its characterisers learned (DESIGN 13):
 * <ul>
 * <li>an OUTCOME event by the post-application prototypes of its channels (the mean over the
 *     partition's sets on the relative time axis of the outcome): "wheel speed left rises to 0.3",
 *     "motor current left rises to 2.1, then falls to 0 at 45 %", "bumpers stays at 0";</li>
 * <li>a CUE event by what its channels showed before the behaviour ({@link CueModel.ChannelSummary}):
 *     "ultrasound front 0.31 (0.12–0.58), low", "camera blob size 9000, red 196 …", "behaviour state
 *     turn (80 %)", and the outcomes that followed it with their numbers of applications.</li>
 * </ul>
 * A categorical channel (Index, Action) by its most frequent value along the outcome ("bumpers 0,
 * then 1 from 45 %"). At most {@value #MOST_CHANNELS} channels an event.
 */
public final class AffordanceWords {
    /** The most channels an event is described by. */
    public static final int MOST_CHANNELS = 5;

    private AffordanceWords() {
    }

    /** {@code e} in words; "" where its characterisers describe nothing of it. */
    public static String describe(BehaviourAffordances entry, AffordanceEvent e) {
        return e.kind() == AffordanceEvent.Kind.CUE ? cue(entry, e) : outcome(entry, e);
    }

    private static String outcome(BehaviourAffordances entry, AffordanceEvent e) {
        List<String> parts = new ArrayList<>();
        for (String channel : e.channels()) {
            if (parts.size() >= MOST_CHANNELS) {
                parts.add("…");
                break;
            }
            TrajectoryPrototype p = prototype(entry, e, channel);
            if (p instanceof NumericPrototype n) {
                parts.add(channel + " " + shape(n.mean(0)));
            } else if (p instanceof CategoricalPrototype c) {
                parts.add(channel + " " + modes(c.mode()));
            }
        }
        return String.join("; ", parts);
    }

    private static TrajectoryPrototype prototype(BehaviourAffordances entry, AffordanceEvent e, String channel) {
        for (String name : e.characterisers()) {
            EventCharacteriser c = entry.characterisers().get(name);
            if (c instanceof PrototypeEventCharacteriser pc) {
                TrajectoryPrototype t = pc.prototype(e.partition(), channel, Part.POST).orElse(null);
                if (t != null) {
                    return t;
                }
            }
        }
        return null;
    }

    /** A categorical curve in words: "stays 0", "0, then 1 from 45 %, then 0 from 90 %". */
    static String modes(String[] mode) {
        StringBuilder b = new StringBuilder();
        int n = mode.length;
        int changes = 0;
        for (int i = 0; i < n; i++) {
            if (i == 0) {
                b.append(mode[0]);
            } else if (!mode[i].equals(mode[i - 1])) {
                if (++changes > 3) {
                    b.append(", …");
                    break;
                }
                b.append(", then ").append(mode[i]).append(" from ").append(pct(i, n));
            }
        }
        return changes == 0 ? "stays " + b : b.toString();
    }

    /** A curve in words: stays, rises, falls, rises then falls (with where, in % of the outcome). */
    static String shape(double[] v) {
        int n = v.length;
        double a = v[0];
        double z = v[n - 1];
        double hi = Double.NEGATIVE_INFINITY;
        double lo = Double.POSITIVE_INFINITY;
        int hiAt = 0;
        int loAt = 0;
        for (int i = 0; i < n; i++) {
            if (v[i] > hi) {
                hi = v[i];
                hiAt = i;
            }
            if (v[i] < lo) {
                lo = v[i];
                loAt = i;
            }
        }
        double range = hi - lo;
        double scale = Math.max(Math.max(Math.abs(hi), Math.abs(lo)), 1e-9);
        if (range < 0.05 * scale || range < 1e-9) {
            return "stays at " + num(a);
        }
        if (hi > Math.max(a, z) + 0.25 * range && hiAt < n - 1) {
            return "rises to " + num(hi) + " at " + pct(hiAt, n) + ", then falls to " + num(z) + " by "
                    + pct(settle(v, hiAt, z, range), n);
        }
        if (lo < Math.min(a, z) - 0.25 * range && loAt < n - 1) {
            return "falls to " + num(lo) + " at " + pct(loAt, n) + ", then rises to " + num(z) + " by "
                    + pct(settle(v, loAt, z, range), n);
        }
        int at = settle(v, 0, z, range);
        return (z > a ? "rises to " : "falls to ") + num(z) + (at > 0 ? " by " + pct(at, n) : "");
    }

    /** The first point from {@code from} on where the curve is within a tenth of the range of {@code z} and stays. */
    private static int settle(double[] v, int from, double z, double range) {
        int at = v.length - 1;
        for (int i = v.length - 1; i >= from; i--) {
            if (Math.abs(v[i] - z) > 0.1 * range) {
                break;
            }
            at = i;
        }
        return at;
    }

    private static String pct(int i, int n) {
        return Math.round(100.0 * i / (n - 1)) + " %";
    }

    private static String cue(BehaviourAffordances entry, AffordanceEvent e) {
        CueModel model = null;
        for (String name : e.characterisers()) {
            if (entry.characterisers().get(name) instanceof PrototypeEventCharacteriser pc && pc.getCueModel().isPresent()) {
                model = pc.getCueModel().get();
                break;
            }
        }
        CueModel.CueEvent ce = model == null ? null : model.getEvent(e.partition());
        if (ce == null) {
            return "";
        }
        List<String> parts = new ArrayList<>();
        for (CueModel.ChannelSummary s : ce.summaries()) {
            if (!ce.channels().contains(s.channel())) {
                continue;
            }
            if (parts.size() >= MOST_CHANNELS) {
                parts.add("…");
                break;
            }
            parts.add(summary(model.getSpace(), s));
        }
        StringBuilder out = new StringBuilder(String.join("; ", parts));
        out.append(" — then ");
        int k = 0;
        for (Map.Entry<Integer, Integer> o : ce.outcomes().entrySet()) {
            out.append(k++ == 0 ? "" : ", ").append("DSG ").append(o.getKey()).append(" (").append(o.getValue())
                    .append(" of ").append(ce.support()).append(')');
        }
        return out.toString();
    }

    private static String summary(CueSpace space, CueModel.ChannelSummary s) {
        if (!s.numeric()) {
            return s.channel() + " " + s.mode() + " (" + Math.round(100 * s.share()) + " %)";
        }
        CueSpace.Channel ch = space.channels().stream().filter(c -> c.id().equals(s.channel())).findFirst().orElse(null);
        StringBuilder b = new StringBuilder(s.channel());
        for (int j = 0; j < s.components().size(); j++) {
            if (s.components().size() > 1) {
                b.append(j == 0 ? " " : ", ").append(s.components().get(j));
            }
            b.append(' ').append(num(s.mean()[j]));
            if (s.components().size() == 1) {
                b.append(" (").append(num(s.min()[j])).append('–').append(num(s.max()[j])).append(')');
            }
            if (ch != null) {
                // against every set's view: the mean over the channel's points of this component
                double all = 0;
                double sd = 0;
                for (int p = 0; p < space.points(); p++) {
                    all += space.mean(ch.offset() + j * space.points() + p);
                    sd += space.scale(ch.offset() + j * space.points() + p);
                }
                all /= space.points();
                sd /= space.points();
                double z = (s.mean()[j] - all) / sd;
                if (z <= -0.5) {
                    b.append(", low");
                } else if (z >= 0.5) {
                    b.append(", high");
                }
            }
        }
        return b.toString();
    }

    private static String num(double v) {
        double a = Math.abs(v);
        if (a < 5e-4) {
            return "0";
        }
        if (a >= 1000) {
            return String.format(Locale.ROOT, "%.0f", v);
        }
        if (a >= 10) {
            return String.format(Locale.ROOT, "%.1f", v);
        }
        return String.format(Locale.ROOT, "%.2f", v).replaceAll("0+$", "").replaceAll("\\.$", "");
    }
}
