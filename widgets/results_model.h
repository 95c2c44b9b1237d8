#pragma once

#include <QAbstractTableModel>
#include <QString>

#include <vector>

namespace sinergia::widgets {

/// One row of the results table: a planning run of this session.
struct ResultRow {
    int id = 0;
    QString status, query, planner, basis;
    quint32 seed = 0;
    double timeSeconds = 0.0;
    qulonglong iterations = 0, treeNodes = 0, collisionChecks = 0;
    double lengthRad = 0.0;
    double humanLikeness = -1.0;  ///< Q_P, < 0 when unknown
    int waypoints = 0;
};

/// The session's runs as a table; Qt::UserRole gives the raw value for sorting.
class ResultsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Id, Status, Query, Planner, Basis, Seed, Time, Iterations, TreeNodes, Checks, Length, HumanLikeness, ColumnCount };

    explicit ResultsModel(QObject* parent = nullptr);

    void setRows(std::vector<ResultRow> rows);
    void addRow(ResultRow row);
    const ResultRow& row(int index) const { return m_rows[size_t(index)]; }
    int rowOfId(int id) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<ResultRow> m_rows;
};

}  // namespace sinergia::widgets
