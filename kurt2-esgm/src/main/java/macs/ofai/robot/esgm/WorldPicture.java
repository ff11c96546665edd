package macs.ofai.robot.esgm;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import javax.imageio.ImageIO;

import macs.ofai.robot.kurt2.world.Polygon;
import macs.ofai.robot.kurt2.world.World;

/**
 * A PNG of a world seen from above, with poses drawn on it: a dot where an application began and a
 * short stroke along the heading, coloured by a label (e.g. the learned partition). Walls and
 * fixed obstacles grey, heavy boxes and drums dark red, light ones orange at their marks.
 */
public final class WorldPicture {
    /** One pose to draw: metres, radians, and its label. */
    public record Mark(double x, double y, double theta, String label) {
    }

    private static final Color[] PALETTE = {new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c),
        new Color(0x9467bd), new Color(0x8c564b), new Color(0xe377c2), new Color(0x17becf), new Color(0xbcbd22)};

    private final World world;
    private final List<Mark> marks = new ArrayList<>();
    private final Map<String, Color> colours = new LinkedHashMap<>();

    public WorldPicture(World world) {
        this.world = world;
    }

    /** Adds a pose with its label; labels get colours in the order they first come. */
    public WorldPicture mark(double x, double y, double theta, String label) {
        marks.add(new Mark(x, y, theta, label));
        colours.computeIfAbsent(label, l -> PALETTE[colours.size() % PALETTE.length]);
        return this;
    }

    /**
     * Writes the picture, {@code pixelsPerMetre} to the metre, to {@code file} (whole or not at
     * all: written beside it, then moved over it).
     *
     * @throws IOException if it cannot be written
     */
    public void write(Path file, int pixelsPerMetre) throws IOException {
        double minX = Double.POSITIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (World.Fixed f : world.fixed()) {
            for (int i = 0; i < f.shape().size(); i++) {
                minX = Math.min(minX, f.shape().x(i));
                maxX = Math.max(maxX, f.shape().x(i));
                minY = Math.min(minY, f.shape().y(i));
                maxY = Math.max(maxY, f.shape().y(i));
            }
        }
        int legend = 22 * Math.max(1, colours.size()) + 10;
        int w = (int) Math.ceil((maxX - minX) * pixelsPerMetre) + 20;
        int h = (int) Math.ceil((maxY - minY) * pixelsPerMetre) + 20 + legend;
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, w, h);
        double ox = minX;
        double oy = maxY;
        java.util.function.DoubleUnaryOperator px = x -> 10 + (x - ox) * pixelsPerMetre;
        java.util.function.DoubleUnaryOperator py = y -> 10 + (oy - y) * pixelsPerMetre;
        for (World.Fixed f : world.fixed()) {
            fill(g, f.shape(), new Color(0x888888), px, py);
        }
        for (World.Box b : world.boxes()) {
            Polygon atMark = b.shape().translated(b.markX() - b.x(), b.markY() - b.y());
            fill(g, atMark, b.heavy() ? new Color(0x8b1a1a) : new Color(0xff9f1c), px, py);
        }
        g.setStroke(new BasicStroke(1.5f));
        for (Mark m : marks) {
            g.setColor(colours.get(m.label()));
            double cx = px.applyAsDouble(m.x());
            double cy = py.applyAsDouble(m.y());
            g.fill(new Ellipse2D.Double(cx - 3, cy - 3, 6, 6));
            g.draw(new Line2D.Double(cx, cy, cx + 10 * StrictMath.cos(m.theta()), cy - 10 * StrictMath.sin(m.theta())));
        }
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 14));
        int y = h - legend + 18;
        for (var e : colours.entrySet()) {
            g.setColor(e.getValue());
            g.fillOval(12, y - 10, 10, 10);
            g.setColor(Color.BLACK);
            g.drawString(e.getKey(), 30, y);
            y += 22;
        }
        g.dispose();
        macs.ofai.learning.io.AtomicFile.write(file, out -> {
            if (!ImageIO.write(img, "png", out)) {
                throw new IOException("no PNG writer in this JVM for " + file);
            }
        });
    }

    private static void fill(Graphics2D g, Polygon p, Color c, java.util.function.DoubleUnaryOperator px,
            java.util.function.DoubleUnaryOperator py) {
        Path2D path = new Path2D.Double();
        for (int i = 0; i < p.size(); i++) {
            double x = px.applyAsDouble(p.x(i));
            double y = py.applyAsDouble(p.y(i));
            if (i == 0) {
                path.moveTo(x, y);
            } else {
                path.lineTo(x, y);
            }
        }
        path.closePath();
        g.setColor(c);
        g.fill(path);
    }
}
