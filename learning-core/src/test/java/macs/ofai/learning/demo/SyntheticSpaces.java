package macs.ofai.learning.demo;

import java.util.SplittableRandom;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.data.types.Index;

/**
 * Synthetic ApplicationSpaces of a behaviour with known outcomes, for benchmarks and tests: a
 * robot applies "lift" to objects; the outcome (0 lifted, 1 slipped, 2 too heavy) shows in three
 * channels; the other channels follow hidden factors unrelated to the outcome (lighting, posture…)
 * or are constant, each with sensor noise.
 *
 * <p>Channels: "Action" (Action, the same everywhere), "Object class" (Index, the outcome),
 * "Gripper force" (amplitude by outcome), "Arm height" (shape by outcome) and "Sensor 4" …
 * (Double, one of three prototypes chosen by a factor of its own). Stamps every 10 ms, application
 * from a quarter to three quarters of the samples.
 */
public final class SyntheticSpaces {
    private SyntheticSpaces() {
    }

    /** The outcome of set {@code i} of a space of that seed: 0, 1 or 2. */
    public static int outcome(long seed, int i) {
        return new SplittableRandom(seed * 1_000_003L + i).nextInt(3);
    }

    /**
     * A space of {@code sets} TrajectorySets × {@code channels} (≥ 4) channels × {@code samples}
     * samples.
     *
     * @param noise relative sensor noise, e.g. 0.01
     */
    public static ApplicationSpace lift(int sets, int channels, int samples, double noise, long seed) {
        if (channels < 4) {
            throw new IllegalArgumentException("at least 4 channels");
        }
        ApplicationSpace space = new ApplicationSpace("lift");
        long step = 10;
        long begin = step * (samples / 4);
        long end = step * (3L * samples / 4);
        for (int i = 0; i < sets; i++) {
            SplittableRandom r = new SplittableRandom(seed * 7_919L + i * 104_729L + 1);
            int outcome = outcome(seed, i);
            TrajectorySet set = new TrajectorySet(String.format("trial%06d", i));
            GenericTrajectory<Action> action = new GenericTrajectory<>("Action", Action.class, samples);
            GenericTrajectory<Index> object = new GenericTrajectory<>("Object class", Index.class, samples);
            for (int k = 0; k < samples; k++) {
                long t = k * step;
                action.add(t, new Action(t >= begin && t <= end ? "lift" : "idle"));
                object.add(t, new Index(t < begin ? 0 : 10 + outcome));
            }
            set.add(action);
            set.add(object);
            double[] force = new double[samples];
            double[] height = new double[samples];
            long[] times = new long[samples];
            for (int k = 0; k < samples; k++) {
                times[k] = k * step;
                double phase = Math.max(0, Math.min(1, (times[k] - begin) / (double) (end - begin)));
                double after = times[k] < begin ? 0 : 1;
                force[k] = (1 + 0.2 * after * (1 + outcome) * Math.sin(Math.PI * phase)) * (1 + noise * r.nextGaussian());
                double h = switch (outcome) {
                    case 0 -> phase;                                  // lifted: rises and stays
                    case 1 -> Math.sin(Math.PI * phase);              // slipped: rises and falls
                    default -> 0.1 * phase;                           // too heavy: barely moves
                };
                height[k] = 0.5 + after * h + noise * r.nextGaussian() * 0.2;
            }
            set.add(GenericTrajectory.ofDoubles("Gripper force", times, force));
            set.add(GenericTrajectory.ofDoubles("Arm height", times, height));
            for (int c = 4; c < channels; c++) {
                int factor = new SplittableRandom(seed * 31 + c * 1_000_033L + i).nextInt(3);
                double[] v = new double[samples];
                for (int k = 0; k < samples; k++) {
                    double x = (double) k / samples;
                    double proto = switch (factor) {
                        case 0 -> 2 + Math.sin(2 * Math.PI * x * (1 + c % 3));
                        case 1 -> 2 + x * x * 2;
                        default -> 3.5 - x;
                    };
                    v[k] = proto * (1 + noise * r.nextGaussian());
                }
                set.add(GenericTrajectory.ofDoubles("Sensor " + c, times, v));
            }
            set.setBeginOfApplication(begin);
            set.setEndOfApplication(end);
            space.addTrajectorySet(set);
        }
        return space;
    }

    /** Times partitioning of synthetic spaces: {@code SyntheticSpaces <sets> [channels] [samples]}. */
    public static void main(String[] args) {
        int sets = Integer.parseInt(args[0]);
        int channels = args.length > 1 ? Integer.parseInt(args[1]) : 16;
        int samples = args.length > 2 ? Integer.parseInt(args[2]) : 256;
        long t0 = System.nanoTime();
        ApplicationSpace s = lift(sets, channels, samples, 0.01, 1);
        long t1 = System.nanoTime();
        var p = new macs.ofai.learning.partitioning.GraphPartitioner(macs.ofai.learning.data.Part.POST)
                .onProgress(System.err::println);
        p.partition(s);
        long t2 = System.nanoTime();
        System.out.printf("generate %.2f s, partition %.2f s, %d DSGs%n", (t1 - t0) / 1e9, (t2 - t1) / 1e9,
                p.getNumberOfPartitions());
        p.getDependencySubGraphs().forEach(d -> System.out.println(d.extension().size() + " " + d.nodes()));
    }
}
