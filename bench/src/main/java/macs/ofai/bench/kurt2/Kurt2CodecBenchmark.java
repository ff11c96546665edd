package macs.ofai.bench.kurt2;

import java.util.concurrent.TimeUnit;

import macs.ofai.robot.kurt2.CanBus;
import macs.ofai.robot.kurt2.CanException;
import macs.ofai.robot.kurt2.CanFrame;
import macs.ofai.robot.kurt2.InProcessCanNetwork;
import macs.ofai.robot.kurt2.Kurt2Command;
import macs.ofai.robot.kurt2.Kurt2Protocol;
import macs.ofai.robot.kurt2.Kurt2Sensor;
import macs.ofai.robot.kurt2.Odometry;
import macs.ofai.robot.kurt2.Kurt2Geometry;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.infra.Blackhole;

/**
 * Kurt2 frame decoding and encoding on the host: the mix of one 10 ms cycle of the base's frames
 * (encoder, 4 ADC, bumpers, dead reckoning, accumulated encoders, tilt, gyro, rotation unit)
 * decoded, and SPEED_CM commands encoded; frames per second. Also a round trip through the
 * in-process bus.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
public class Kurt2CodecBenchmark {
    private CanFrame[] cycle;
    private Odometry odometry;
    private CanBus a;
    private CanBus b;

    @Setup(Level.Trial)
    public void setUp() throws CanException {
        cycle = new CanFrame[] {
            new Kurt2Sensor.Encoder(120, 118).encode(),
            new Kurt2Sensor.Adc(0, 300, 410, 520, 0).encode(),
            new Kurt2Sensor.Adc(1, 600, 500, 700, 200).encode(),
            new Kurt2Sensor.Adc(2, 0, 500, 2048, 2048).encode(),
            new Kurt2Sensor.Adc(3, 400, 420, 0, 620).encode(),
            new Kurt2Sensor.Bumpers(0, 0).encode(),
            new Kurt2Sensor.DeadReckoning(1234, -567, 89).encode(),
            new Kurt2Sensor.AccumulatedEncoders(100000, 99000).encode(),
            new Kurt2Sensor.Tilt(32768, 32900, 0).encode(),
            new Kurt2Sensor.Gyro(1, 449325990, 1000).encode(),
            new Kurt2Sensor.RotationUnit(0, 2560).encode(),
        };
        odometry = new Odometry(Kurt2Geometry.INDOOR);
        InProcessCanNetwork net = new InProcessCanNetwork("bench");
        a = net.open();
        b = net.open();
    }

    @TearDown(Level.Trial)
    public void tearDown() throws CanException {
        a.close();
        b.close();
    }

    /** Frames decoded per second (11 per invocation), with the encoder frames integrated into odometry. */
    @Benchmark
    @OperationsPerInvocation(11)
    public void decodeSensorFrames(Blackhole bh) {
        for (CanFrame f : cycle) {
            Kurt2Sensor s = Kurt2Protocol.decodeSensor(f);
            if (s instanceof Kurt2Sensor.Encoder e) {
                odometry.update(e.left(), e.right());
            }
            bh.consume(s);
        }
        bh.consume(odometry.theta());
    }

    /** SPEED_CM command frames encoded per second. */
    @Benchmark
    public CanFrame encodeSpeedCommand() {
        return Kurt2Command.SpeedCm.of(25, -25).encode();
    }

    /** Frames per second through the in-process bus (send on one endpoint, receive on the other). */
    @Benchmark
    public CanFrame inProcessRoundTrip() throws CanException {
        a.send(cycle[0]);
        return b.receive(1000);
    }
}
