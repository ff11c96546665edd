package macs.ofai.learning.characterisation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;

import org.junit.jupiter.api.Test;

class MultilayerPerceptronTest {

    @Test
    void backPropagationMatchesFiniteDifferences() {
        Random r = new Random(3);
        double[][] x = new double[7][4];
        int[] y = new int[7];
        for (int e = 0; e < x.length; e++) {
            for (int i = 0; i < 4; i++) {
                x[e][i] = r.nextGaussian();
            }
            y[e] = r.nextInt(3);
        }
        MultilayerPerceptron net = new MultilayerPerceptron(4, 5, 3, 11);
        double[] g = net.gradient(x, y);
        double[] theta = net.getParameters();
        double h = 1e-6;
        for (int i = 0; i < theta.length; i++) {
            net.setParameter(i, theta[i] + h);
            double up = net.loss(x, y);
            net.setParameter(i, theta[i] - h);
            double down = net.loss(x, y);
            net.setParameter(i, theta[i]);
            double numeric = (up - down) / (2 * h);
            assertEquals(numeric, g[i], 1e-7 * Math.max(1, Math.abs(numeric)), "parameter " + i);
        }
    }

    @Test
    void probabilitiesOfAHandSetNetwork() {
        // 1 input, 1 hidden unit, 2 outputs: W1 = 0 and b1 = atanh(0.5) give h = 0.5;
        // W2 = (2, 0), b2 = (0, 0): z = (1, 0), p = (e/(e+1), 1/(e+1))
        double atanh = 0.5 * Math.log(3);
        MultilayerPerceptron net = MultilayerPerceptron.of(1, 1, 2, new double[] {0, atanh, 2, 0, 0, 0});
        double[] p = net.probabilities(new double[] {123});
        assertArrayEquals(new double[] {Math.E / (Math.E + 1), 1 / (Math.E + 1)}, p, 1e-12);
        assertEquals(0, net.classify(new double[] {0}));
        // huge logits do not overflow into NaN
        MultilayerPerceptron big = MultilayerPerceptron.of(1, 1, 2, new double[] {0, atanh, 1e300, 0, 0, 0});
        double[] q = big.probabilities(new double[] {0});
        assertEquals(1.0, q[0]);
        assertEquals(0.0, q[1]);
    }

    @Test
    void learnsXorDeterministically() {
        double[][] x = {{-1, -1}, {-1, 1}, {1, -1}, {1, 1}};
        int[] y = {0, 1, 1, 0};
        MultilayerPerceptron.Training t = new MultilayerPerceptron.Training(2000, 4, 0.1, 0.9, 0.0, 0.01, 5);
        MultilayerPerceptron a = new MultilayerPerceptron(2, 4, 2, 7);
        MultilayerPerceptron.TrainingResult ra = a.train(x, y, t);
        for (int e = 0; e < 4; e++) {
            assertEquals(y[e], a.classify(x[e]), "XOR example " + e);
        }
        assertTrue(ra.loss() < 0.01, "loss " + ra.loss());
        MultilayerPerceptron b = new MultilayerPerceptron(2, 4, 2, 7);
        assertEquals(ra, b.train(x, y, t));
        assertEquals(a, b, "same seed and data, same network bit for bit");
        MultilayerPerceptron c = new MultilayerPerceptron(2, 4, 2, 8);
        assertNotEquals(a.getParameters()[0], c.getParameters()[0]);
    }

    @Test
    void refusesBadInput() {
        MultilayerPerceptron net = new MultilayerPerceptron(2, 2, 2, 1);
        assertThrows(IllegalArgumentException.class, () -> net.probabilities(new double[] {1}));
        assertThrows(IllegalArgumentException.class, () -> net.probabilities(new double[] {1, Double.NaN}));
        assertThrows(IllegalArgumentException.class, () -> new MultilayerPerceptron(0, 2, 2, 1));
        assertThrows(IllegalArgumentException.class, () -> new MultilayerPerceptron(2, 2, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> MultilayerPerceptron.of(1, 1, 2, new double[5]));
        assertThrows(IllegalArgumentException.class,
                () -> MultilayerPerceptron.of(1, 1, 2, new double[] {0, 0, Double.POSITIVE_INFINITY, 0, 0, 0}));
        MultilayerPerceptron.Training t = new MultilayerPerceptron.Training(1, 1, 0.1, 0, 0, 0, 1);
        assertThrows(IllegalArgumentException.class, () -> net.train(new double[][] {{0, 0}}, new int[] {2}, t));
        assertThrows(IllegalArgumentException.class, () -> net.train(new double[0][], new int[0], t));
        assertThrows(IllegalArgumentException.class, () -> new MultilayerPerceptron.Training(1, 1, 0.1, 1.0, 0, 0, 1));
    }
}
