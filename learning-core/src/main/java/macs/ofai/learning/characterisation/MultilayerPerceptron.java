package macs.ofai.learning.characterisation;

import java.io.IOException;
import java.io.InvalidObjectException;
import java.io.ObjectInputStream;
import java.io.Serial;
import java.io.Serializable;
import java.util.Arrays;
import java.util.Objects;
import java.util.Random;

import macs.ofai.learning.data.internal.ChunkedArray;

/**
 * A multilayer perceptron with one hidden layer of tanh units and a softmax output, trained by
 * mini-batch gradient descent with momentum on the mean cross-entropy (the network of spec 4.2,
 * "characterisation of the trajectories using neural networks").
 *
 * <p>p = softmax(W₂ · tanh(W₁ · x + b₁) + b₂). Weights start uniform in ±sqrt(6 / (fan-in +
 * fan-out)) (Glorot and Bengio 2010), biases at 0, drawn from {@link Random} with the given seed;
 * training shuffles with its own seeded {@link Random}. {@link StrictMath} is used for tanh and
 * exp, so the same seed and data give the same network bit for bit on every JVM. A forward or
 * backward pass costs O(hidden · (inputs + outputs)) per example.
 *
 * <p>The parameters are one array: W₁ (hidden × inputs, row-major), b₁, W₂ (outputs × hidden), b₂.
 */
public final class MultilayerPerceptron implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    private final int inputs;
    private final int hidden;
    private final int outputs;
    private final double[] theta;

    /**
     * A network with freshly drawn weights.
     *
     * @throws IllegalArgumentException for fewer than one input or hidden unit, or two outputs
     */
    public MultilayerPerceptron(int inputs, int hidden, int outputs, long seed) {
        checkShape(inputs, hidden, outputs);
        this.inputs = inputs;
        this.hidden = hidden;
        this.outputs = outputs;
        this.theta = new double[size(inputs, hidden, outputs)];
        Random r = new Random(seed);
        double a1 = Math.sqrt(6.0 / (inputs + hidden));
        for (int i = 0; i < hidden * inputs; i++) {
            theta[i] = (2 * r.nextDouble() - 1) * a1;
        }
        double a2 = Math.sqrt(6.0 / (hidden + outputs));
        int w2 = hidden * inputs + hidden;
        for (int i = 0; i < outputs * hidden; i++) {
            theta[w2 + i] = (2 * r.nextDouble() - 1) * a2;
        }
    }

    /**
     * A network with the given parameters (for readers), laid out as the class comment says.
     *
     * @throws IllegalArgumentException if the length does not fit the shape or a value is not finite
     */
    public static MultilayerPerceptron of(int inputs, int hidden, int outputs, double[] parameters) {
        return new MultilayerPerceptron(inputs, hidden, outputs, parameters.clone(), true);
    }

    private MultilayerPerceptron(int inputs, int hidden, int outputs, double[] theta, boolean check) {
        checkShape(inputs, hidden, outputs);
        checkParameters(theta, size(inputs, hidden, outputs));
        this.inputs = inputs;
        this.hidden = hidden;
        this.outputs = outputs;
        this.theta = theta;
    }

    private static void checkShape(int inputs, int hidden, int outputs) {
        if (inputs < 1 || hidden < 1 || outputs < 2) {
            throw new IllegalArgumentException("a perceptron needs at least 1 input, 1 hidden unit and 2 outputs, not "
                    + inputs + ", " + hidden + ", " + outputs);
        }
        if (parameters(inputs, hidden, outputs) > MAX_PARAMETERS) {
            throw new IllegalArgumentException("perceptron too large: " + inputs + " inputs, " + hidden + " hidden, "
                    + outputs + " outputs need " + parameters(inputs, hidden, outputs) + " parameters, at most "
                    + MAX_PARAMETERS);
        }
    }

    private static void checkParameters(double[] theta, int expected) {
        if (theta == null || theta.length != expected) {
            throw new IllegalArgumentException("perceptron: " + (theta == null ? 0 : theta.length)
                    + " parameters where the shape needs " + expected);
        }
        for (int i = 0; i < theta.length; i++) {
            if (!Double.isFinite(theta[i])) {
                throw new IllegalArgumentException("perceptron: parameter " + i + " is " + theta[i]);
            }
        }
    }

    /** The most parameters (weights and biases) a perceptron may have: 2<sup>22</sup> (32 MiB of doubles). */
    public static final int MAX_PARAMETERS = 1 << 22;

    /** The number of parameters of a perceptron of that shape (a long: it may exceed an int). */
    public static long parameters(int inputs, int hidden, int outputs) {
        return (long) hidden * inputs + hidden + (long) outputs * hidden + outputs;
    }

    private static int size(int inputs, int hidden, int outputs) {
        return hidden * inputs + hidden + outputs * hidden + outputs;
    }

    public int getInputs() {
        return inputs;
    }

    public int getHidden() {
        return hidden;
    }

    public int getOutputs() {
        return outputs;
    }

    /** A copy of the parameters, laid out as the class comment says. */
    public double[] getParameters() {
        return theta.clone();
    }

    /**
     * The output probabilities for input {@code x}: non-negative, summing to 1, never NaN.
     *
     * @throws IllegalArgumentException if {@code x} has the wrong length or a value that is not finite
     */
    public double[] probabilities(double[] x) {
        checkInput(x);
        double[] h = new double[hidden];
        double[] p = new double[outputs];
        forward(theta, x, h, p);
        return p;
    }

    private void checkInput(double[] x) {
        if (x.length != inputs) {
            throw new IllegalArgumentException("perceptron of " + inputs + " inputs given " + x.length);
        }
        for (int i = 0; i < x.length; i++) {
            if (!Double.isFinite(x[i])) {
                throw new IllegalArgumentException("perceptron input " + i + " is " + x[i]);
            }
        }
    }

    /** The output with the highest probability (the lower one on a tie). */
    public int classify(double[] x) {
        return argmax(probabilities(x));
    }

    static int argmax(double[] p) {
        int best = 0;
        for (int k = 1; k < p.length; k++) {
            if (p[k] > p[best]) {
                best = k;
            }
        }
        return best;
    }

    private void forward(double[] w, double[] x, double[] h, double[] p) {
        int b1 = hidden * inputs;
        int w2 = b1 + hidden;
        int b2 = w2 + outputs * hidden;
        for (int j = 0; j < hidden; j++) {
            double a = w[b1 + j];
            int row = j * inputs;
            for (int i = 0; i < inputs; i++) {
                a += w[row + i] * x[i];
            }
            h[j] = StrictMath.tanh(a);
        }
        double max = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < outputs; k++) {
            double z = w[b2 + k];
            int row = w2 + k * hidden;
            for (int j = 0; j < hidden; j++) {
                z += w[row + j] * h[j];
            }
            p[k] = z;
            max = Math.max(max, z);
        }
        double sum = 0.0;
        for (int k = 0; k < outputs; k++) {
            p[k] = StrictMath.exp(p[k] - max); // shifted: no overflow, the largest term is 1
            sum += p[k];
        }
        for (int k = 0; k < outputs; k++) {
            p[k] /= sum;
        }
    }

    /** The mean cross-entropy −log p(y) over the examples, each p floored at 10⁻³⁰⁰. */
    public double loss(double[][] x, int[] y) {
        double[] h = new double[hidden];
        double[] p = new double[outputs];
        double sum = 0.0;
        for (int e = 0; e < x.length; e++) {
            checkInput(x[e]);
            forward(theta, x[e], h, p);
            sum -= Math.log(Math.max(p[checkLabel(y[e])], 1e-300));
        }
        return x.length == 0 ? 0.0 : sum / x.length;
    }

    private int checkLabel(int y) {
        if (y < 0 || y >= outputs) {
            throw new IllegalArgumentException("label " + y + " outside 0.." + (outputs - 1));
        }
        return y;
    }

    /**
     * The gradient of the mean cross-entropy over examples {@code order[from..to)} with respect to
     * the parameters (back-propagation), added into {@code g} (which is cleared first).
     */
    void gradient(double[][] x, int[] y, int[] order, int from, int to, double[] g) {
        Arrays.fill(g, 0.0);
        int b1 = hidden * inputs;
        int w2 = b1 + hidden;
        int b2 = w2 + outputs * hidden;
        double[] h = new double[hidden];
        double[] p = new double[outputs];
        double[] dh = new double[hidden];
        for (int q = from; q < to; q++) {
            int e = order[q];
            double[] xe = x[e];
            forward(theta, xe, h, p);
            p[y[e]] -= 1.0; // dLoss/dz = p − onehot(y)
            Arrays.fill(dh, 0.0);
            for (int k = 0; k < outputs; k++) {
                double dz = p[k];
                g[b2 + k] += dz;
                int row = w2 + k * hidden;
                for (int j = 0; j < hidden; j++) {
                    g[row + j] += dz * h[j];
                    dh[j] += dz * theta[row + j];
                }
            }
            for (int j = 0; j < hidden; j++) {
                double da = dh[j] * (1.0 - h[j] * h[j]);
                g[b1 + j] += da;
                int row = j * inputs;
                for (int i = 0; i < inputs; i++) {
                    g[row + i] += da * xe[i];
                }
            }
        }
        double scale = 1.0 / (to - from);
        for (int i = 0; i < g.length; i++) {
            g[i] *= scale;
        }
    }

    /** The gradient of the mean cross-entropy over all examples (for tests of back-propagation). */
    double[] gradient(double[][] x, int[] y) {
        int[] order = new int[x.length];
        Arrays.setAll(order, i -> i);
        double[] g = new double[theta.length];
        gradient(x, y, order, 0, x.length, g);
        return g;
    }

    /** Overwrites parameter {@code i} (for tests of back-propagation). */
    void setParameter(int i, double value) {
        theta[i] = value;
    }

    /**
     * How the network is trained.
     *
     * @param epochs       the largest number of passes over the examples, &ge; 1
     * @param batchSize    examples per gradient step, &ge; 1
     * @param learningRate step size, &gt; 0
     * @param momentum     in [0, 1)
     * @param weightDecay  L2 penalty on the weights (not the biases), &ge; 0
     * @param targetLoss   training stops once the mean cross-entropy falls below this, &ge; 0
     * @param seed         the seed of the shuffling
     */
    public record Training(int epochs, int batchSize, double learningRate, double momentum, double weightDecay,
            double targetLoss, long seed) implements Serializable {
        public Training {
            if (epochs < 1 || batchSize < 1 || !(learningRate > 0) || !Double.isFinite(learningRate)
                    || !(momentum >= 0 && momentum < 1) || !(weightDecay >= 0) || !Double.isFinite(weightDecay)
                    || !(targetLoss >= 0)) {
                throw new IllegalArgumentException("bad training settings " + epochs + ", " + batchSize + ", "
                        + learningRate + ", " + momentum + ", " + weightDecay + ", " + targetLoss);
            }
        }
    }

    /** What training did: the passes made and the mean cross-entropy on the examples after them. */
    public record TrainingResult(int epochs, double loss) implements Serializable {
    }

    /**
     * Trains on examples {@code x} with labels {@code y} (in 0 … outputs−1).
     *
     * @throws IllegalArgumentException for no examples, lengths that disagree, a bad label or input
     * @throws IllegalStateException    if training diverges (a parameter stops being finite); the
     *                                  network is then unusable and should be discarded
     */
    public TrainingResult train(double[][] x, int[] y, Training t) {
        Objects.requireNonNull(t, "training");
        if (x.length == 0 || x.length != y.length) {
            throw new IllegalArgumentException("training needs examples with one label each, given " + x.length
                    + " examples and " + y.length + " labels");
        }
        for (int e = 0; e < x.length; e++) {
            checkInput(x[e]);
            checkLabel(y[e]);
        }
        int n = x.length;
        int[] order = new int[n];
        Arrays.setAll(order, i -> i);
        Random r = new Random(t.seed());
        double[] g = new double[theta.length];
        double[] v = new double[theta.length];
        int b1 = hidden * inputs;
        int w2 = b1 + hidden;
        int b2 = w2 + outputs * hidden;
        double loss = loss(x, y);
        int epoch = 0;
        while (epoch < t.epochs() && loss >= t.targetLoss()) {
            for (int i = n - 1; i > 0; i--) { // Fisher-Yates
                int j = r.nextInt(i + 1);
                int s = order[i];
                order[i] = order[j];
                order[j] = s;
            }
            for (int from = 0; from < n; from += t.batchSize()) {
                gradient(x, y, order, from, Math.min(n, from + t.batchSize()), g);
                for (int i = 0; i < theta.length; i++) {
                    boolean bias = (i >= b1 && i < w2) || i >= b2;
                    double gi = bias ? g[i] : g[i] + t.weightDecay() * theta[i];
                    v[i] = t.momentum() * v[i] - t.learningRate() * gi;
                    theta[i] += v[i];
                }
            }
            epoch++;
            loss = loss(x, y);
            if (!Double.isFinite(loss)) {
                break;
            }
        }
        for (double w : theta) {
            if (!Double.isFinite(w)) {
                throw new IllegalStateException("perceptron training diverged (learning rate " + t.learningRate()
                        + " too large?)");
            }
        }
        return new TrainingResult(epoch, loss);
    }

    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof MultilayerPerceptron m && inputs == m.inputs && hidden == m.hidden
                && outputs == m.outputs && Arrays.equals(theta, m.theta);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(theta);
    }

    @Override
    public String toString() {
        return "MultilayerPerceptron[" + inputs + "-" + hidden + "-" + outputs + "]";
    }

    /** The serial form: a proxy whose parameters travel in chunks ({@link ChunkedArray}), checked as {@link #of} checks. */
    @Serial
    private Object writeReplace() {
        return new SerialForm(inputs, hidden, outputs, ChunkedArray.of(theta));
    }

    private record SerialForm(int inputs, int hidden, int outputs, ChunkedArray theta) implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        @Serial
        private Object readResolve() throws InvalidObjectException {
            try {
                return new MultilayerPerceptron(inputs, hidden, outputs,
                        theta.get(double[].class, MAX_PARAMETERS), true);
            } catch (RuntimeException e) {
                throw new InvalidObjectException("corrupt MultilayerPerceptron: " + e.getMessage());
            }
        }
    }

    /**
     * The direct serial form that releases before the chunked one wrote (an old affordance store
     * being imported): read under the stream's filter, then checked as {@link #of} checks.
     */
    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        try {
            checkShape(inputs, hidden, outputs);
            checkParameters(theta, size(inputs, hidden, outputs));
        } catch (RuntimeException e) {
            throw new InvalidObjectException("corrupt MultilayerPerceptron: " + e.getMessage());
        }
    }
}
